// stepgraph_render_check: renders one built-in scene offscreen and compares it with its
// baseline (the driver of KIND render tests, cmake/StepgraphTesting.cmake), or compares an
// image that another command wrote.
//
//   stepgraph_render_check --scene NAME --out CANDIDATE.png [--size WxH] [--scale S]
//                          [--baseline BASELINE.png --threshold T]
//   stepgraph_render_check --compare CANDIDATE.png --baseline BASELINE.png --threshold T
//   stepgraph_render_check --list
//
// Exit codes: 0 pass, 1 image mismatch or missing baseline, 2 usage error or no display.
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <string>

#include "GuiScenes.h"
#include "ImageCompare.h"
#include "TestData.h"
#include "stepgraph/views/Display.h"
#include "stepgraph/views/Export.h"
#include "stepgraph/views/SkeletonView.h"
#include "stepgraph/views/StepBarsView.h"
#include "stepgraph/views/VelocityBandView.h"

namespace {

using namespace stepgraph;
namespace fs = std::filesystem;

void renderBars(views::StepPanels panels, int highlight, const fs::path& out,
                const views::ExportOptions& options) {
  views::StepBarsView view;
  view.setGraph(test::sampleWalkRunGraph());
  views::StepBarsOptions o;
  o.panels = panels;
  view.setOptions(o);
  view.setHighlightedTake(highlight);
  views::exportFigure(view, out, options);
}

void renderBands(bool overlay, bool highlight, const fs::path& out,
                 const views::ExportOptions& options) {
  views::VelocityBandView view;
  const TransitionGraph graph = test::sampleWalkRunGraph();
  view.setGraph(graph);
  if (overlay) view.setOverlay(test::sampleOverlay(graph));
  if (highlight) view.setHighlightedTake(2);
  views::exportFigure(view, out, options);
}

void renderSkeleton(int frame, bool pair, const fs::path& out,
                    const views::ExportOptions& options) {
  const test::LoadedTake take = test::loadWalkRunTake();
  views::SkeletonView view;
  views::CharacterStyle style;
  style.label = "127_04 (CMU, stand > walk > run)";
  const int c = view.addCharacter(take.motion, style);
  view.setContacts(c, take.steps.contacts);
  if (pair) {
    views::CharacterStyle second;
    second.label = "127_04 again, 1.2 m to the side";
    second.offsetM = Eigen::Vector3d(0.0, 0.0, -1.2);
    const int d = view.addCharacter(take.motion, second);
    view.setContacts(d, take.steps.contacts);
  }
  view.setFrame(frame);
  views::exportFigure(view, out, options);
}

// Two takes captured in different places (127_04 and 16_15), started side by side: the second
// is moved to the first one's start and walks one lane over.
void renderAlignedPair(int frame, const fs::path& out, const views::ExportOptions& options) {
  const test::LoadedTake first = test::loadWalkRunTake();
  const test::LoadedTake second = test::loadSteadyWalkTake();
  views::SkeletonView view;
  views::SkeletonViewOptions o;
  o.alignStarts = true;
  o.laneSpacingM = 1.0;
  view.setOptions(o);
  views::CharacterStyle a;
  a.label = "127_04 (stand > walk > run)";
  view.setContacts(view.addCharacter(first.motion, a), first.steps.contacts);
  views::CharacterStyle b;
  b.label = "16_15 (walk), start aligned";
  view.setContacts(view.addCharacter(second.motion, b), second.steps.contacts);
  view.setFrame(frame);
  views::exportFigure(view, out, options);
}

using SceneFn = std::function<void(const fs::path&, const views::ExportOptions&)>;

const std::map<std::string, SceneFn>& scenes() {
  static const std::map<std::string, SceneFn> table = {
      {"bars_before",
       [](auto& out, auto& o) { renderBars(views::StepPanels::Before, -1, out, o); }},
      {"bars_after", [](auto& out, auto& o) { renderBars(views::StepPanels::After, -1, out, o); }},
      {"bars_both", [](auto& out, auto& o) { renderBars(views::StepPanels::Both, 3, out, o); }},
      {"bands", [](auto& out, auto& o) { renderBands(false, false, out, o); }},
      {"bands_overlay", [](auto& out, auto& o) { renderBands(true, false, out, o); }},
      {"bands_highlight", [](auto& out, auto& o) { renderBands(false, true, out, o); }},
      {"skeleton_frame_60", [](auto& out, auto& o) { renderSkeleton(60, false, out, o); }},
      {"skeleton_frame_220", [](auto& out, auto& o) { renderSkeleton(220, false, out, o); }},
      {"skeleton_frame_380", [](auto& out, auto& o) { renderSkeleton(380, false, out, o); }},
      {"skeleton_pair", [](auto& out, auto& o) { renderSkeleton(300, true, out, o); }},
      {"skeleton_aligned_pair", [](auto& out, auto& o) { renderAlignedPair(200, out, o); }},
  };
  return table;
}

int usage(const std::string& message) {
  std::cerr << "stepgraph_render_check: " << message
            << "\nusage: stepgraph_render_check --scene NAME --out FILE [--size WxH] [--scale S]"
               " [--baseline FILE --threshold T]\n"
               "       stepgraph_render_check --compare FILE --baseline FILE --threshold T\n"
               "       stepgraph_render_check --list\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "--list") {
      for (const auto& [name, fn] : scenes()) std::cout << name << "\n";
      return 0;
    }
    if (key.rfind("--", 0) != 0 || i + 1 >= argc) return usage("bad argument '" + key + "'");
    args[key.substr(2)] = argv[++i];
  }
  try {
    fs::path candidate;
    if (args.count("compare")) {
      candidate = args["compare"];
      if (!fs::exists(candidate)) {
        std::cerr << "FAIL: the command under test wrote no image " << candidate << "\n";
        return 1;
      }
    } else {
      if (!args.count("scene") || !args.count("out")) return usage("--scene and --out needed");
      const auto scene = scenes().find(args["scene"]);
      if (scene == scenes().end()) return usage("unknown scene '" + args["scene"] + "'");
      views::ExportOptions options;
      if (args.count("size")) {
        const auto size = views::parseImageSize(args["size"]);
        if (!size) return usage("bad --size '" + args["size"] + "'");
        options.size = *size;
      }
      if (args.count("scale")) options.scale = std::stod(args["scale"]);
      candidate = args["out"];
      fs::create_directories(candidate.parent_path());
      scene->second(candidate, options);
      std::cout << "rendered " << args["scene"] << " to " << candidate.string() << "\n";
    }
    if (!args.count("baseline")) return 0;
    const double threshold = args.count("threshold") ? std::stod(args["threshold"]) : 1.0;
    const test::BaselineCheck check =
        test::checkAgainstBaseline(candidate, args["baseline"], threshold);
    std::cout << (check.passed ? "PASS: " : "FAIL: ") << check.message << "\n";
    return check.passed ? 0 : 1;
  } catch (const views::DisplayUnavailableError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const test::MissingDataError& e) {
    std::cerr << e.what() << "\n";
    return test::dataRequired() ? 1 : 77;  // 77: CTest SKIP_RETURN_CODE
  } catch (const std::exception& e) {
    std::cerr << "FAIL: " << e.what() << "\n";
    return 1;
  }
}
