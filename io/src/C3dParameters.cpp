// The C3D parameter section (C3dParameters.h).

#include "C3dParameters.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/SafeText.h"

namespace stepgraph::io::c3d {

namespace {

// Names are meant to be A-Z, 0-9 and _; writers also use lower case and blanks (Qualisys:
// "Uncropped Measurement Length"). Control bytes and NULs never start a real record.
bool nameChar(unsigned char c) {
  return c >= 0x20 && c < 0x7F;
}

bool sameName(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(a[i])) !=
        std::toupper(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

bool knownType(int type) {
  return type == -1 || type == 1 || type == 2 || type == 4;
}

}  // namespace

std::string trimField(std::string_view text) {
  const size_t nul = text.find('\0');
  if (nul != std::string_view::npos) text = text.substr(0, nul);
  return std::string(trimmed(text));
}

Parameters::Parameters(const Bytes& bytes, size_t start, size_t blocks) : bytes_(bytes) {
  const size_t want = blocks * kBlockBytes;
  const size_t end = std::min(bytes.size(), start + want);
  if (end < start + want) {
    warnings_.push_back("the parameter section declares " + std::to_string(blocks) +
                        " blocks but the file ends after " + std::to_string(end - start) +
                        " of its bytes: read to the end of the file");
  }
  read(start, end);
  // Group names for the parameters (a group record may come after its parameters).
  std::map<int, std::string> names;
  for (const Group& g : groups_) names.emplace(g.id, g.name);
  std::map<int, std::pair<int, std::string>> orphans;
  for (Parameter& p : params_) {
    const auto it = names.find(p.groupId);
    if (it != names.end()) {
      p.group = it->second;
    } else {
      auto& o = orphans[p.groupId];
      if (o.first++ == 0) o.second = p.name;
    }
  }
  for (const auto& [id, o] : orphans) {
    notes_.push_back(std::to_string(o.first) + " parameter" + (o.first == 1 ? "" : "s") +
                     " of group " + std::to_string(id) + " (" + quoteToken(o.second) +
                     (o.first == 1 ? "" : ", ...") +
                     "), which has no group record: kept without a group name");
  }
  std::map<std::string, int> seen;
  for (const Group& g : groups_) {
    if (++seen[toLower(g.name)] == 2) {
      notes_.push_back("two groups are named " + quoteToken(g.name) + ": both are searched");
    }
  }
}

bool Parameters::plausibleRecord(size_t offset, size_t end) const {
  if (offset == end) return true;  // the section's end
  if (offset > end || !bytes_.has(offset, 1)) return false;
  const int nameLength = static_cast<std::int8_t>(*bytes_.at(offset));
  if (nameLength == 0) return true;  // the end marker
  if (offset + 2 > end) return false;
  const int groupId = static_cast<std::int8_t>(*bytes_.at(offset + 1));
  if (groupId == 0) return false;
  const size_t length = static_cast<size_t>(nameLength < 0 ? -nameLength : nameLength);
  if (offset + 2 + length + 2 > end) return false;
  for (size_t i = 0; i < length; ++i) {
    if (!nameChar(*bytes_.at(offset + 2 + i))) return false;
  }
  if (groupId > 0) {
    const size_t typeAt = offset + 2 + length + 2;
    if (typeAt + 2 > end) return false;
    if (!knownType(static_cast<std::int8_t>(*bytes_.at(typeAt)))) return false;
    if (*bytes_.at(typeAt + 1) > 7) return false;
  }
  return true;
}

void Parameters::read(size_t start, size_t end) {
  size_t o = start + 4;  // after the section's 4-byte header
  // Each record takes at least 5 bytes, so a section of N bytes holds at most N / 5 records:
  // the loop below ends whatever the offsets say.
  const size_t maxRecords = (end - std::min(end, start)) / 5 + 1;
  for (size_t record = 0; record < maxRecords; ++record) {
    if (o + 1 > end) break;  // the section ends without an end marker: nothing more to read
    const int nameLength = bytes_.i8(o, "a parameter record");
    if (nameLength == 0) break;  // the end marker
    if (o + 2 > end) break;
    const int groupId = bytes_.i8(o + 1, "a parameter record");
    const size_t length = static_cast<size_t>(nameLength < 0 ? -nameLength : nameLength);
    const size_t nameAt = o + 2;
    if (nameAt + length + 2 > end) {
      warnings_.push_back("the parameter record at byte " + std::to_string(o) +
                          " runs past the end of the section: the rest of it is ignored");
      break;
    }
    const std::string name(bytes_.text(nameAt, length, "a parameter name"));
    if (groupId == 0) {
      warnings_.push_back("the parameter record at byte " + std::to_string(o) + " (" +
                          quoteToken(name) +
                          ") has group id 0 (expected a negative id for a group, positive for a "
                          "parameter): the rest of the section is ignored");
      break;
    }
    const size_t offsetAt = nameAt + length;
    const int pointer = bytes_.i16(offsetAt, "a parameter offset");
    const size_t body = offsetAt + 2;

    // The record's own extent: where its description length byte should be, and its end.
    Parameter param;
    size_t dataEnd = body;  // no byte before this may start the next record
    if (groupId > 0) {
      if (body + 2 > end) {
        warnings_.push_back("the parameter " + quoteToken(name) + " at byte " + std::to_string(o) +
                            " is cut by the end of the section: the rest of it is ignored");
        break;
      }
      param.groupId = groupId;
      param.name = name;
      param.offset = o;
      param.type = bytes_.i8(body, "a parameter type");
      const size_t dimCount = bytes_.u8(body + 1, "a parameter's dimension count");
      if (!knownType(param.type) || dimCount > 7) {
        warnings_.push_back("the parameter " + quoteToken(name) + " at byte " + std::to_string(o) +
                            " has type " + std::to_string(param.type) + " and " +
                            std::to_string(dimCount) +
                            " dimensions (expected type -1, 1, 2 or 4 and at most 7 "
                            "dimensions): the rest of the parameter section is ignored");
        break;
      }
      if (body + 2 + dimCount > end) {
        warnings_.push_back("the dimensions of parameter " + quoteToken(name) + " at byte " +
                            std::to_string(o) +
                            " run past the end of the section: the rest of it is ignored");
        break;
      }
      size_t elements = 1;
      for (size_t d = 0; d < dimCount; ++d) {
        const int dim = bytes_.u8(body + 2 + d, "a parameter dimension");
        param.dims.push_back(dim);
        elements *= static_cast<size_t>(dim);  // at most 255^7: no overflow in 64 bits
      }
      param.elements = elements;
      param.dataOffset = body + 2 + dimCount;
      const size_t dataBytes = elements * param.elementBytes();
      if (dataBytes > end - std::min(end, param.dataOffset)) {
        warnings_.push_back("the parameter " + quoteToken(name) + " at byte " + std::to_string(o) +
                            " declares " + std::to_string(dataBytes) +
                            " bytes of data, more than the section holds after it: the rest of "
                            "the parameter section is ignored");
        break;
      }
      dataEnd = param.dataOffset + dataBytes;
    }
    const size_t descriptionAt = dataEnd;
    size_t natural = descriptionAt;
    if (descriptionAt < end) natural = descriptionAt + 1 + *bytes_.at(descriptionAt);

    // The next record: the offset when it leads to one; else the same offset with its bytes
    // swapped (a writer of the wrong byte order); else the record's own end.
    size_t next = 0;
    bool last = pointer == 0;
    if (!last) {
      auto acceptable = [&](long long target) {
        return target > static_cast<long long>(o) && target >= static_cast<long long>(dataEnd) &&
               target <= static_cast<long long>(end) &&
               plausibleRecord(static_cast<size_t>(target), end);
      };
      const long long byPointer = static_cast<long long>(offsetAt) + pointer;
      const auto raw = bytes_.at(offsetAt);
      const int swappedPointer = static_cast<std::int16_t>(bytes_.processor() == Processor::Mips
                                                               ? (raw[0] | (raw[1] << 8))
                                                               : ((raw[0] << 8) | raw[1]));
      const long long bySwapped = static_cast<long long>(offsetAt) + swappedPointer;
      const std::string what = (groupId < 0 ? "group " : "parameter ") + quoteToken(name);
      if (acceptable(byPointer)) {
        next = static_cast<size_t>(byPointer);
      } else if (acceptable(bySwapped)) {
        next = static_cast<size_t>(bySwapped);
        notes_.push_back("the offset after " + what + " (byte " + std::to_string(offsetAt) +
                         ") leads to byte " + std::to_string(byPointer) +
                         ", not a record; with its two bytes swapped it leads to the next "
                         "record (byte " +
                         std::to_string(bySwapped) + "): followed that");
      } else if (acceptable(static_cast<long long>(natural))) {
        next = natural;
        notes_.push_back("the offset after " + what + " (byte " + std::to_string(offsetAt) +
                         ") leads to byte " + std::to_string(byPointer) +
                         ", not a record: continued at the record's end (byte " +
                         std::to_string(natural) + ")");
      } else {
        warnings_.push_back("the offset after " + what + " (byte " + std::to_string(offsetAt) +
                            ") leads to byte " + std::to_string(byPointer) +
                            " and the record ends at byte " + std::to_string(natural) +
                            ", neither a record: the rest of the parameter section is ignored");
        last = true;
      }
    }
    // The description, where there is room for it before the next record (a writer that left
    // out the length byte gives the next record's offset right there).
    std::string description;
    const size_t limit = last ? end : next;
    if (descriptionAt < limit) {
      const size_t described =
          std::min<size_t>(*bytes_.at(descriptionAt), limit - descriptionAt - 1);
      description = trimField(bytes_.text(descriptionAt + 1, described, "a description"));
    } else if (!last && descriptionAt == limit) {
      notes_.push_back(std::string(groupId < 0 ? "the group " : "the parameter ") +
                       quoteToken(name) + " at byte " + std::to_string(o) +
                       " has no description length byte: read without a description");
    }
    if (groupId < 0) {
      groups_.push_back({-groupId, trimField(name), std::move(description), o});
    } else {
      param.description = std::move(description);
      params_.push_back(std::move(param));
    }
    if (last) break;
    o = next;
  }
}

const Parameter* Parameters::find(std::string_view group, std::string_view name) const {
  for (const Parameter& p : params_) {
    if (!p.group.empty() && sameName(p.group, group) && sameName(p.name, name)) return &p;
  }
  return nullptr;
}

std::vector<double> Parameters::numbers(const Parameter& p, bool asUnsigned) const {
  std::vector<double> out;
  if (p.type == -1) return out;
  out.reserve(p.elements);
  const Decoder& d = bytes_.decoder();
  for (size_t i = 0; i < p.elements; ++i) {
    const unsigned char* at = bytes_.at(p.dataOffset + i * p.elementBytes());
    switch (p.type) {
      case 1:
        out.push_back(static_cast<double>(*at));
        break;
      case 2:
        out.push_back(asUnsigned ? static_cast<double>(d.u16(at)) : static_cast<double>(d.i16(at)));
        break;
      default:
        out.push_back(static_cast<double>(d.f32(at)));
        break;
    }
  }
  return out;
}

double Parameters::number(std::string_view group, std::string_view name, double fallback,
                          bool asUnsigned) const {
  const Parameter* p = find(group, name);
  if (!p) return fallback;
  const std::vector<double> values = numbers(*p, asUnsigned);
  return values.empty() ? fallback : values.front();
}

std::vector<std::string> Parameters::strings(const Parameter& p) const {
  std::vector<std::string> out;
  if (p.type != -1) return out;
  if (p.dims.size() <= 1) {
    out.push_back(trimField(bytes_.text(p.dataOffset, p.elements, "a text parameter")));
    return out;
  }
  const size_t width = static_cast<size_t>(p.dims[0]);
  size_t count = 1;
  for (size_t d = 1; d < p.dims.size(); ++d) count *= static_cast<size_t>(p.dims[d]);
  out.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    out.push_back(trimField(bytes_.text(p.dataOffset + i * width, width, "a text parameter")));
  }
  return out;
}

std::vector<std::string> Parameters::strings(std::string_view group, std::string_view name) const {
  const Parameter* p = find(group, name);
  return p ? strings(*p) : std::vector<std::string>{};
}

std::vector<std::string> Parameters::continued(std::string_view group, std::string_view name,
                                               size_t count) const {
  std::vector<std::string> out;
  for (int part = 1; out.size() < count && part < 1000; ++part) {
    const std::string key =
        part == 1 ? std::string(name) : std::string(name) + std::to_string(part);
    const Parameter* p = find(group, key);
    if (!p) break;
    for (std::string& s : strings(*p)) out.push_back(std::move(s));
  }
  if (out.size() > count) out.resize(count);
  return out;
}

std::vector<double> Parameters::continuedNumbers(std::string_view group, std::string_view name,
                                                 size_t count) const {
  std::vector<double> out;
  for (int part = 1; out.size() < count && part < 1000; ++part) {
    const std::string key =
        part == 1 ? std::string(name) : std::string(name) + std::to_string(part);
    const Parameter* p = find(group, key);
    if (!p) break;
    for (double v : numbers(*p)) out.push_back(v);
  }
  if (out.size() > count) out.resize(count);
  return out;
}

}  // namespace stepgraph::io::c3d
