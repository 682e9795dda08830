#pragma once
// Writes small C3D files for the reader's tests: any processor (Intel, DEC, SGI/MIPS), int16 or
// float storage, any parameters, and the quirks real writers produce on purpose (an offset with
// swapped bytes, a record without its description length byte, parameters of a group that has
// no record, two groups of one name). Written from the C3D format description, independently
// of the reader (no code shared with io/src).

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace stepgraph::test {

class C3dWriter {
 public:
  enum class Cpu : unsigned char { Intel = 84, Dec = 85, Mips = 86 };

  struct Point {
    double x = 0, y = 0, z = 0;
    double residual = 0;  ///< the fourth word (negative = invalid); int16 storage: as a word
  };

  explicit C3dWriter(Cpu cpu = Cpu::Intel, bool floats = true) : cpu_(cpu), floats_(floats) {}

  Cpu cpu() const { return cpu_; }
  bool floats() const { return floats_; }

  // --- Header fields (the standard POINT parameters are written from them unless told not) ---
  int firstFrame = 1;
  double rateHz = 100.0;
  double scale = -0.1;             ///< POINT:SCALE; its sign is forced by the storage in bytes()
  int analogValuesPerFrame = 0;    ///< header word 3
  int analogSamplesPerFrame = 0;   ///< header word 10
  bool writeStandardPoint = true;  ///< POINT:USED, FRAMES, SCALE, RATE, DATA_START, LABELS, UNITS
  std::string units = "mm";        ///< POINT:UNITS ("" for none)
  std::vector<std::string> labels;
  /// Header events: time (s) and 4-character label.
  std::vector<std::pair<float, std::string>> headerEvents;

  /// Frames of points (each frame: one Point per label) and their analog values.
  std::vector<std::vector<Point>> frames;
  std::vector<std::vector<double>> analog;  ///< per frame, analogValuesPerFrame raw values

  // --- Parameters -----------------------------------------------------------------------
  int group(const std::string& name, int id = 0) {
    if (id == 0) id = nextGroupId_++;
    records_.push_back({true, id, name, 0, {}, {}, "group " + name});
    return id;
  }
  /// A parameter of group `id` (which need not have a record). Type -1 char, 1 byte, 2 int16,
  /// 4 float; `data` raw in the file's byte order (use the encoders below).
  void param(int groupId, const std::string& name, int type, std::vector<int> dims,
             std::string data, const std::string& description = "a parameter") {
    records_.push_back({false, groupId, name, type, std::move(dims), std::move(data), description});
  }
  void ints(int groupId, const std::string& name, const std::vector<int>& values, bool scalar) {
    std::string data;
    for (int v : values) data += i16(v);
    param(groupId, name, 2,
          scalar ? std::vector<int>{} : std::vector<int>{static_cast<int>(values.size())}, data);
  }
  void floatsParam(int groupId, const std::string& name, const std::vector<double>& values,
                   std::vector<int> dims) {
    std::string data;
    for (double v : values) data += f32(v);
    param(groupId, name, 4, std::move(dims), data);
  }
  void text(int groupId, const std::string& name, const std::string& value) {
    param(groupId, name, -1, {static_cast<int>(value.size())}, value);
  }
  void texts(int groupId, const std::string& name, const std::vector<std::string>& values,
             int width) {
    std::string data;
    for (const auto& v : values) {
      std::string cell = v.substr(0, static_cast<size_t>(width));
      cell.resize(static_cast<size_t>(width), ' ');
      data += cell;
    }
    param(groupId, name, -1, {width, static_cast<int>(values.size())}, data);
  }

  /// Quirks, by parameter name (the first record of that name).
  std::string swapOffsetOf;         ///< its offset word written with the bytes swapped
  std::string noDescriptionByteOf;  ///< written without its description length byte
  int pointGroup() {
    if (pointGroup_ == 0) pointGroup_ = group("POINT");
    return pointGroup_;
  }

  // --- Encoders in the file's byte order ---------------------------------------------------
  std::string u16(unsigned v) const {
    const unsigned char lo = static_cast<unsigned char>(v & 0xFF);
    const unsigned char hi = static_cast<unsigned char>((v >> 8) & 0xFF);
    return cpu_ == Cpu::Mips ? std::string{static_cast<char>(hi), static_cast<char>(lo)}
                             : std::string{static_cast<char>(lo), static_cast<char>(hi)};
  }
  std::string i16(int v) const { return u16(static_cast<unsigned>(v) & 0xFFFFu); }
  std::string f32(double value) const {
    float f = static_cast<float>(value);
    if (cpu_ == Cpu::Dec) f *= 4.0f;  // VAX F: the IEEE number four times larger ...
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    if (cpu_ == Cpu::Dec && value == 0.0) bits = 0;
    std::string out(4, '\0');
    if (cpu_ == Cpu::Mips) {
      for (int i = 0; i < 4; ++i)
        out[static_cast<size_t>(i)] = static_cast<char>(bits >> (24 - 8 * i));
    } else if (cpu_ == Cpu::Dec) {
      // ... with its two 16-bit words swapped, each little-endian.
      const std::uint32_t swapped = (bits << 16) | (bits >> 16);
      for (int i = 0; i < 4; ++i)
        out[static_cast<size_t>(i)] = static_cast<char>(swapped >> (8 * i));
    } else {
      for (int i = 0; i < 4; ++i) out[static_cast<size_t>(i)] = static_cast<char>(bits >> (8 * i));
    }
    return out;
  }

  /// The file.
  std::string bytes() {
    const double storedScale = floats_ ? -std::abs(scale) : std::abs(scale);
    std::vector<Record> records = records_;
    const int nPoints = static_cast<int>(labels.size());
    const int nFrames = static_cast<int>(frames.size());
    // The data starts after the parameter section: size it first with a placeholder.
    int dataStart = 0;
    std::string section;
    for (int pass = 0; pass < 2; ++pass) {
      records = records_;
      if (writeStandardPoint) {
        const int g = pointGroupId(records);
        auto add = [&](const std::string& name, int type, std::vector<int> dims, std::string data) {
          records.push_back({false, g, name, type, std::move(dims), std::move(data), "standard"});
        };
        add("USED", 2, {}, u16(static_cast<unsigned>(nPoints)));
        add("FRAMES", 2, {}, u16(static_cast<unsigned>(nFrames)));
        add("SCALE", 4, {}, f32(storedScale));
        add("RATE", 4, {}, f32(rateHz));
        add("DATA_START", 2, {}, u16(static_cast<unsigned>(dataStart)));
        std::string labelData;
        int width = 4;
        for (const auto& l : labels)
          width = std::max(width, static_cast<int>(std::min<size_t>(l.size(), 32)));
        for (const auto& l : labels) {
          std::string cell = l.substr(0, static_cast<size_t>(width));
          cell.resize(static_cast<size_t>(width), ' ');
          labelData += cell;
        }
        if (!labels.empty() && labels.size() <= 255) add("LABELS", -1, {width, nPoints}, labelData);
        if (!units.empty()) add("UNITS", -1, {static_cast<int>(units.size())}, units);
      }
      section = parameterSection(records);
      dataStart = 2 + static_cast<int>(section.size() / 512);
    }
    std::string file(512, '\0');
    file[0] = 2;  // the parameter section starts at block 2
    file[1] = 0x50;
    put(file, 2, u16(static_cast<unsigned>(nPoints)));
    put(file, 4, u16(static_cast<unsigned>(analogValuesPerFrame)));
    put(file, 6, u16(static_cast<unsigned>(firstFrame) & 0xFFFFu));
    put(file, 8, u16(static_cast<unsigned>(firstFrame + nFrames - 1) & 0xFFFFu));
    put(file, 12, f32(storedScale));
    put(file, 16, u16(static_cast<unsigned>(dataStart)));
    put(file, 18, u16(static_cast<unsigned>(analogSamplesPerFrame)));
    put(file, 20, f32(rateHz));
    if (!headerEvents.empty()) {
      put(file, 298, u16(12345));
      put(file, 300, u16(static_cast<unsigned>(headerEvents.size())));
      for (size_t i = 0; i < headerEvents.size() && i < 18; ++i) {
        put(file, 304 + 4 * i, f32(headerEvents[i].first));
        file[376 + i] = 1;
        std::string label = headerEvents[i].second;
        label.resize(4, ' ');
        put(file, 396 + 4 * i, label);
      }
    }
    file += section;
    for (size_t f = 0; f < frames.size(); ++f) {
      for (const Point& p : frames[f]) {
        if (floats_) {
          file += f32(p.x) + f32(p.y) + f32(p.z) + f32(p.residual);
        } else {
          const double s = std::abs(scale);
          file += i16(static_cast<int>(std::lround(p.x / s))) +
                  i16(static_cast<int>(std::lround(p.y / s))) +
                  i16(static_cast<int>(std::lround(p.z / s))) + i16(static_cast<int>(p.residual));
        }
      }
      if (f < analog.size()) {
        for (double v : analog[f]) file += floats_ ? f32(v) : i16(static_cast<int>(v));
      }
    }
    file.resize((file.size() + 511) / 512 * 512, '\0');
    return file;
  }

 private:
  struct Record {
    bool isGroup = false;
    int id = 0;
    std::string name;
    int type = 0;
    std::vector<int> dims;
    std::string data;
    std::string description;
  };

  static void put(std::string& file, size_t at, const std::string& bytes) {
    file.replace(at, bytes.size(), bytes);
  }

  int pointGroupId(std::vector<Record>& records) {
    for (const Record& r : records) {
      if (r.isGroup && r.name == "POINT") return r.id;
    }
    const int id = nextGroupId_ + 50;
    records.insert(records.begin(), {true, id, "POINT", 0, {}, {}, "points"});
    return id;
  }

  std::string parameterSection(const std::vector<Record>& records) const {
    std::vector<std::string> bodies;
    bool swapped = false, missing = false;
    std::string out;
    out += std::string{1, 0x50, 0, static_cast<char>(cpu_)};  // block count patched below
    for (size_t i = 0; i < records.size(); ++i) {
      const Record& r = records[i];
      std::string body;
      if (!r.isGroup) {
        body += static_cast<char>(r.type);
        body += static_cast<char>(r.dims.size());
        for (int d : r.dims) body += static_cast<char>(d);
        body += r.data;
      }
      const bool dropDescription = !missing && !r.isGroup && r.name == noDescriptionByteOf;
      if (dropDescription) {
        missing = true;
      } else {
        body += static_cast<char>(r.description.size());
        body += r.description;
      }
      const bool lastRecord = i + 1 == records.size();
      const unsigned offset = lastRecord ? 0u : static_cast<unsigned>(body.size() + 2);
      out += static_cast<char>(r.name.size());
      out += static_cast<char>(r.isGroup ? -r.id : r.id);
      out += r.name;
      std::string word = u16(offset);
      if (!swapped && r.name == swapOffsetOf) {
        std::swap(word[0], word[1]);
        swapped = true;
      }
      out += word + body;
    }
    out += std::string(2, '\0');
    out.resize((out.size() + 511) / 512 * 512, '\0');
    out[2] = static_cast<char>(out.size() / 512);
    return out;
  }

  Cpu cpu_;
  bool floats_;
  std::vector<Record> records_;
  int nextGroupId_ = 1;
  int pointGroup_ = 0;
};

}  // namespace stepgraph::test
