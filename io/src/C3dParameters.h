#pragma once
// Internal to the C3D reader: the parameter section, read record by record.
//
// A record: name length (signed byte, negative = locked; 0 ends the section), group id (signed
// byte: negative for a group, the group's id for a parameter), the name, a signed 16-bit offset
// from that word to the next record, then for a group a description (length byte, text), for a
// parameter its type (-1 char, 1 byte, 2 int16, 4 float), dimension count and dimensions (bytes),
// the data and a description. Writers get this wrong in ways the shared files show, and the
// reader survives each:
//   * an offset with its two bytes swapped (the SGI sample02 files): followed only when it
//     lands on a record; else the swapped value, or the record's own end, is taken (a note says
//     which);
//   * a record without its description length byte (an OptiTrack writer): the offset is
//     followed, so the next record is found, and the description is empty;
//   * parameters naming a group that has no record: kept, unnamed (lookups by group name do not
//     find them);
//   * two groups with one name: lookups search both;
//   * a dimension of 0: an empty parameter (no data), not an error.
// Every count is checked against the section before anything is read or allocated.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "C3dBinary.h"

namespace stepgraph::io::c3d {

struct Group {
  int id = 0;
  std::string name;  ///< as stored (normally upper case)
  std::string description;
  size_t offset = 0;
};

struct Parameter {
  int groupId = 0;
  std::string group;  ///< the group's name; empty when the group has no record
  std::string name;
  int type = 0;  ///< -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;
  size_t offset = 0;      ///< of the record
  size_t dataOffset = 0;  ///< of the data
  size_t elements = 0;    ///< product of dims (1 for a scalar)
  std::string description;

  size_t elementBytes() const { return static_cast<size_t>(type < 0 ? -type : type); }
};

class Parameters {
 public:
  /// Reads the section starting at byte `start` (its 4-byte header first) and spanning `blocks`
  /// 512-byte blocks (cut at the end of the file).
  Parameters(const Bytes& bytes, size_t start, size_t blocks);

  const std::vector<Group>& groups() const { return groups_; }
  const std::vector<Parameter>& all() const { return params_; }
  /// How unusual records were read (repaired offsets, parameters without a group record).
  const std::vector<std::string>& notes() const { return notes_; }
  /// Where the section could not be read to its end.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// GROUP:NAME (case-insensitive), searched in every group of that name; nullptr when absent.
  const Parameter* find(std::string_view group, std::string_view name) const;

  /// Values as numbers (char parameters give none). Integers as stored: int16 signed, bytes
  /// unsigned; `asUnsigned` reads int16 as unsigned 16-bit (POINT:USED, FRAMES, DATA_START).
  std::vector<double> numbers(const Parameter& p, bool asUnsigned = false) const;
  /// First value as a number, or `fallback` when the parameter is absent or empty.
  double number(std::string_view group, std::string_view name, double fallback,
                bool asUnsigned = false) const;
  /// A char parameter as strings: dims[0] is the length of each, the rest count them (one
  /// string for 0 or 1 dimension). Trailing blanks and NULs are removed.
  std::vector<std::string> strings(const Parameter& p) const;
  std::vector<std::string> strings(std::string_view group, std::string_view name) const;
  /// "POINT:LABELS", "POINT:LABELS2", ... concatenated (labels past 255 points), at most
  /// `count` of them.
  std::vector<std::string> continued(std::string_view group, std::string_view name,
                                     size_t count) const;
  std::vector<double> continuedNumbers(std::string_view group, std::string_view name,
                                       size_t count) const;

  const Bytes& bytes() const { return bytes_; }

 private:
  void read(size_t start, size_t end);
  /// Whether a record could start at `offset`: a 0 name length (the end), or a plausible name
  /// and group id that fit before `end`.
  bool plausibleRecord(size_t offset, size_t end) const;

  const Bytes& bytes_;
  std::vector<Group> groups_;
  std::vector<Parameter> params_;
  std::vector<std::string> notes_;
  std::vector<std::string> warnings_;
};

/// Trailing blanks and NULs removed, and leading blanks.
std::string trimField(std::string_view text);

}  // namespace stepgraph::io::c3d
