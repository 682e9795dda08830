// The annotations file (AnnotationsFile.h, docs/annotations.md).
#include "stepgraph/io/AnnotationsFile.h"

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "JsonRead.h"
#include "stepgraph/analytics/Text.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/Manifest.h"
#include "stepgraph/io/Sha256.h"

namespace stepgraph::io {

using nlohmann::ordered_json;

namespace {

// JSON paths as a reader types them: keys that are not identifiers in quotes and brackets. A
// key longer than 200 bytes is cut (a 3 MB key was echoed whole into every message about it).
std::string takePath(const std::string& id) {
  return "takes[" +
         ordered_json(shortened(id)).dump(-1, ' ', false, ordered_json::error_handler_t::replace) +
         "]";
}

// A value from the file, for a message: its JSON, cut at 200 bytes.
std::string shown(const ordered_json& v) {
  return shortened(v.dump(-1, ' ', false, ordered_json::error_handler_t::replace));
}

class Reader {
 public:
  explicit Reader(AnnotationsRead& out) : out_(out) {}

  void error(const std::string& where, const std::string& message) {
    out_.errors.push_back({where, message});
  }

  // Unknown keys are errors: a typo must not silently drop an annotation.
  bool onlyKeys(const ordered_json& object, const std::string& where,
                const std::vector<std::string>& known) {
    bool ok = true;
    for (const auto& kv : object.items()) {
      if (std::find(known.begin(), known.end(), kv.key()) != known.end()) continue;
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      error(where.empty() ? shortened(kv.key()) : where + "." + shortened(kv.key()),
            "unknown key (expected one of: " + list + ")");
      ok = false;
    }
    return ok;
  }

  bool frame(const ordered_json& v, const std::string& where, int& frame) {
    if (!v.is_number_integer() || v.get<long long>() < 0 ||
        v.get<long long>() > std::numeric_limits<int>::max()) {
      error(where, std::string("expected a file frame: a whole number >= 0 (0-based, as "
                               "`stepgraph inspect` counts them), found ") +
                       (v.is_number() ? shown(v) : v.type_name()));
      return false;
    }
    frame = static_cast<int>(v.get<long long>());
    return true;
  }

  bool text(const ordered_json& v, const std::string& where, std::string& s, bool nonEmpty) {
    if (!v.is_string()) {
      error(where, std::string("expected a string, found ") + v.type_name());
      return false;
    }
    s = v.get<std::string>();
    if (nonEmpty && s.find_first_not_of(" \t\r\n") == std::string::npos) {
      error(where, "expected a reason (free text), found an empty string");
      return false;
    }
    return true;
  }

  // A take's contact edits by foot and frame, for the contradiction check.
  struct ContactIndex {
    std::map<int, size_t> sets[2];      // on_frame -> edit (index into take.contacts)
    std::map<int, size_t> removals[2];  // remove_at_frame -> edit
  };

  void contact(const ordered_json& v, const std::string& where, TakeAnnotation& take,
               ContactIndex& index) {
    if (!v.is_object()) {
      error(where, std::string("expected an object {\"foot\": \"left\", \"on_frame\": N, "
                               "\"off_frame\": M} or {\"foot\": \"right\", \"remove_at_frame\": "
                               "N}, found ") +
                       v.type_name());
      return;
    }
    bool ok = onlyKeys(v, where, {"foot", "on_frame", "off_frame", "remove_at_frame"});
    ContactEdit e;
    e.where = where;
    if (!v.contains("foot")) {
      error(where, "missing \"foot\" (expected \"left\" or \"right\")");
      ok = false;
    } else if (!v["foot"].is_string() || (v["foot"] != "left" && v["foot"] != "right")) {
      error(where + ".foot", "expected \"left\" or \"right\", found " + shown(v["foot"]));
      ok = false;
    } else {
      e.foot = v["foot"] == "left" ? Foot::Left : Foot::Right;
    }
    const bool on = v.contains("on_frame"), off = v.contains("off_frame");
    const bool remove = v.contains("remove_at_frame");
    if (remove && (on || off)) {
      error(where,
            "either on_frame and off_frame (set a contact) or remove_at_frame (remove one), "
            "not both");
      return;
    }
    if (remove) {
      e.kind = ContactEdit::Kind::Remove;
      ok = frame(v["remove_at_frame"], where + ".remove_at_frame", e.atFrame) && ok;
    } else if (on && off) {
      e.kind = ContactEdit::Kind::Set;
      ok = frame(v["on_frame"], where + ".on_frame", e.onFrame) && ok;
      ok = frame(v["off_frame"], where + ".off_frame", e.offFrame) && ok;
      if (ok && e.offFrame < e.onFrame) {
        error(where + ".off_frame", "off_frame " + std::to_string(e.offFrame) +
                                        " is before on_frame " + std::to_string(e.onFrame) +
                                        " (expected the last frame in contact, inclusive)");
        ok = false;
      }
    } else if (on || off) {
      error(where, std::string("missing \"") + (on ? "off_frame" : "on_frame") +
                       "\" (a contact interval needs both on_frame and off_frame)");
      return;
    } else {
      error(where,
            "expected on_frame and off_frame (set a contact) or remove_at_frame (remove "
            "one)");
      return;
    }
    if (!ok) return;
    // Edits of one foot must not contradict each other: two intervals on the same frames, or a
    // removal inside an interval the file itself sets. Looked up in the foot's intervals and
    // removals by frame (a take may hold thousands of edits: pairwise checks were quadratic).
    using Kind = ContactEdit::Kind;
    const int side = e.foot == Foot::Left ? 0 : 1;
    auto& sets = index.sets[side];
    auto& removals = index.removals[side];
    // The set interval that holds `frame`, if any (the intervals kept never overlap).
    auto setHolding = [&](int frame) -> const ContactEdit* {
      auto it = sets.upper_bound(frame);
      if (it == sets.begin()) return nullptr;
      const ContactEdit& set = take.contacts[(--it)->second];
      return set.offFrame >= frame ? &set : nullptr;
    };
    const ContactEdit* other = nullptr;
    int clash = -1;
    if (e.kind == Kind::Set) {
      auto it = sets.upper_bound(e.offFrame);
      if (it != sets.begin()) {
        const ContactEdit& before = take.contacts[std::prev(it)->second];
        if (before.offFrame >= e.onFrame) {
          other = &before;
          clash = std::max(e.onFrame, before.onFrame);
        }
      }
      if (!other) {
        const auto removal = removals.lower_bound(e.onFrame);
        if (removal != removals.end() && removal->first <= e.offFrame) {
          other = &take.contacts[removal->second];
          clash = removal->first;
        }
      }
    } else if ((other = setHolding(e.atFrame))) {
      clash = e.atFrame;
    }
    if (other) {
      error(where, "contradicts " + other->where + ": both edit the " + footName(e.foot) +
                       " foot on file frame " + std::to_string(clash) +
                       " (expected one edit per contact)");
      return;
    }
    if (e.kind == Kind::Set) {
      sets.emplace(e.onFrame, take.contacts.size());
    } else {
      removals.emplace(e.atFrame, take.contacts.size());
    }
    take.contacts.push_back(e);
  }

  void take(const std::string& id, const ordered_json& v, Annotations& annotations) {
    const std::string where = takePath(id);
    if (id.empty()) {
      error(where, "expected a take id (the manifest's `file` value), found an empty key");
      return;
    }
    if (!v.is_object()) {
      error(where, std::string("expected an object with exclude, contacts, labels or note, "
                               "found ") +
                       v.type_name());
      return;
    }
    onlyKeys(v, where, {"exclude", "contacts", "labels", "note"});
    TakeAnnotation t;
    t.where = where;
    if (v.contains("exclude")) {
      std::string reason;
      if (text(v["exclude"], where + ".exclude", reason, true)) t.excludeReason = reason;
    }
    if (v.contains("contacts")) {
      const ordered_json& list = v["contacts"];
      if (!list.is_array()) {
        error(where + ".contacts",
              std::string("expected an array of contact edits, found ") + list.type_name());
      } else {
        ContactIndex index;
        for (size_t i = 0; i < list.size(); ++i)
          contact(list[i], where + ".contacts[" + std::to_string(i) + "]", t, index);
      }
    }
    if (v.contains("labels")) {
      std::string labels;
      if (text(v["labels"], where + ".labels", labels, false)) {
        try {
          t.labels = parseActions(labels);
        } catch (const std::invalid_argument& e) {
          error(where + ".labels", e.what());
        }
      }
    }
    if (v.contains("note")) text(v["note"], where + ".note", t.note, false);
    annotations.takes[id] = std::move(t);
  }

 private:
  AnnotationsRead& out_;
};

}  // namespace

AnnotationsRead annotationsFromJson(std::string_view text, const std::string& displayName) {
  AnnotationsRead out;
  out.annotations.source = displayName;
  out.annotations.sha256 = sha256Hex(text);
  // Strict, as every reader of JSON (a key given twice is an error) and linear in time.
  const ordered_json doc = detail::parseJsonStrict<ordered_json>(text, displayName, false);
  Reader r(out);
  if (!doc.is_object()) {
    r.error("", std::string("expected a JSON object {\"schema\": \"") + kAnnotationsSchema +
                    "\", \"takes\": {...}}, found " + doc.type_name());
    return out;
  }
  r.onlyKeys(doc, "", {"schema", "takes"});
  if (!doc.contains("schema")) {
    r.error("schema", std::string("missing (expected \"") + kAnnotationsSchema + "\")");
  } else if (doc["schema"] != kAnnotationsSchema) {
    r.error("schema",
            std::string("expected \"") + kAnnotationsSchema + "\", found " + shown(doc["schema"]));
  }
  if (!doc.contains("takes")) {
    r.error("takes", "missing (expected an object of takes by their manifest file value)");
  } else if (!doc["takes"].is_object()) {
    r.error("takes", std::string("expected an object of takes by their manifest file value, "
                                 "found ") +
                         doc["takes"].type_name());
  } else {
    for (const auto& kv : doc["takes"].items()) r.take(kv.key(), kv.value(), out.annotations);
  }
  return out;
}

AnnotationsRead readAnnotations(const std::filesystem::path& path) {
  return annotationsFromJson(readFileText(path), path.string());
}

std::string annotationsToJson(const Annotations& annotations) {
  auto str = [](const std::string& s) { return ordered_json(s).dump(); };
  std::string out = "{\n  \"schema\": " + str(kAnnotationsSchema) + ",\n  \"takes\": {";
  bool firstTake = true;
  for (const auto& [id, take] : annotations.takes) {
    out += firstTake ? "\n" : ",\n";
    firstTake = false;
    out += "    " + str(id) + ": {";
    std::vector<std::string> fields;
    if (take.excludeReason) fields.push_back("\"exclude\": " + str(*take.excludeReason));
    if (!take.contacts.empty()) {
      std::string list = "\"contacts\": [";
      for (size_t i = 0; i < take.contacts.size(); ++i) {
        const ContactEdit& e = take.contacts[i];
        list += i ? ",\n        " : "\n        ";
        list += "{\"foot\": " + str(footName(e.foot));
        if (e.kind == ContactEdit::Kind::Set) {
          list += ", \"on_frame\": " + std::to_string(e.onFrame) +
                  ", \"off_frame\": " + std::to_string(e.offFrame) + "}";
        } else {
          list += ", \"remove_at_frame\": " + std::to_string(e.atFrame) + "}";
        }
      }
      fields.push_back(list + "\n      ]");
    }
    if (take.labels) {
      std::string labels;
      for (const std::string& l : *take.labels) labels += (labels.empty() ? "" : ">") + l;
      fields.push_back("\"labels\": " + str(labels));
    }
    if (!take.note.empty()) fields.push_back("\"note\": " + str(take.note));
    for (size_t i = 0; i < fields.size(); ++i) out += (i ? ",\n      " : "\n      ") + fields[i];
    out += fields.empty() ? "}" : "\n    }";
  }
  out += firstTake ? "}\n}\n" : "\n  }\n}\n";
  return out;
}

void writeAnnotations(const Annotations& annotations, const std::filesystem::path& path) {
  writeFileAtomic(path, annotationsToJson(annotations));
}

}  // namespace stepgraph::io
