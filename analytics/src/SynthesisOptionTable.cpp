// The synthesis options (SynthesisOptionTable.h): the "synthesis" rows of the generated option
// table bound to their fields by the X-macros of OptionRows.h; the profile, an enum, has its codec
// here.
#include "stepgraph/analytics/SynthesisOptionTable.h"

#include <stdexcept>
#include <type_traits>

#include "OptionRows.h"
#include "stepgraph/analytics/OptionTable.h"
#include "stepgraph/analytics/SynthesisProfile.h"
#include "stepgraph/analytics/Text.h"

namespace stepgraph {

namespace {

const OptionSpec& synthesisRow(std::string_view key) {
  const OptionSpec* spec = findOption(key);
  if (spec == nullptr || spec->group != "synthesis")
    throw std::invalid_argument("unknown synthesis option '" + std::string(key) + "'");
  return *spec;
}

template <typename T>
void setField(T& field, const OptionSpec& spec, std::string_view value) {
  if constexpr (std::is_same_v<T, bool>) {
    field = parseOptionBoolean(spec, value);
  } else if constexpr (std::is_same_v<T, int>) {
    field = parseOptionInteger(spec, value);
  } else {
    field = parseOptionNumber(spec, value);
  }
}

template <typename T>
std::string fieldText(const T& field) {
  if constexpr (std::is_same_v<T, bool>) {
    return field ? "true" : "false";
  } else if constexpr (std::is_same_v<T, int>) {
    return std::to_string(field);
  } else {
    return shortestText(field);
  }
}

}  // namespace

void setSynthesisOption(SynthesisSettings& settings, std::string_view key, std::string_view value) {
  const OptionSpec& spec = synthesisRow(key);
  SynthesisOptions& o = settings.options;
  SynthesisRequest& r = settings.request;
  if (key == "synthesis.profile") {
    r.profile = *profileKindFromName(parseOptionChoice(spec, value));
    return;
  }
#define STEPGRAPH_SET(KEY, FIELD) \
  if (key == KEY) return setField(o.FIELD, spec, value);
#define STEPGRAPH_SET_REQUEST(KEY, FIELD) \
  if (key == KEY) return setField(r.FIELD, spec, value);
  STEPGRAPH_OPTION_FIELDS_SYNTHESIS(STEPGRAPH_SET)
  STEPGRAPH_OPTION_FIELDS_REQUEST(STEPGRAPH_SET_REQUEST)
#undef STEPGRAPH_SET
#undef STEPGRAPH_SET_REQUEST
  throw std::logic_error("option table: " + spec.key + " is bound to no field");
}

std::string synthesisOptionValue(const SynthesisSettings& settings, std::string_view key) {
  const OptionSpec& spec = synthesisRow(key);
  const SynthesisOptions& o = settings.options;
  const SynthesisRequest& r = settings.request;
  if (key == "synthesis.profile") return profileKindName(r.profile);
#define STEPGRAPH_GET(KEY, FIELD) \
  if (key == KEY) return fieldText(o.FIELD);
#define STEPGRAPH_GET_REQUEST(KEY, FIELD) \
  if (key == KEY) return fieldText(r.FIELD);
  STEPGRAPH_OPTION_FIELDS_SYNTHESIS(STEPGRAPH_GET)
  STEPGRAPH_OPTION_FIELDS_REQUEST(STEPGRAPH_GET_REQUEST)
#undef STEPGRAPH_GET
#undef STEPGRAPH_GET_REQUEST
  throw std::logic_error("option table: " + spec.key + " is bound to no field");
}

void checkSynthesisOptionRanges(const SynthesisOptions& o) {
#define STEPGRAPH_CHECK(KEY, FIELD)                                       \
  if constexpr (!std::is_same_v<std::decay_t<decltype(o.FIELD)>, bool>) { \
    checkOptionRange(option(KEY), static_cast<double>(o.FIELD));          \
  }
  STEPGRAPH_OPTION_FIELDS_SYNTHESIS(STEPGRAPH_CHECK)
#undef STEPGRAPH_CHECK
}

}  // namespace stepgraph
