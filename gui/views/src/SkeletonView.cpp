#include "stepgraph/views/SkeletonView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkCylinderSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>
#include "FontFiles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/StepDetection.h"

namespace stepgraph::views {

namespace {

constexpr double kPi = 3.14159265358979323846;

unsigned char byte(double c) {
  return static_cast<unsigned char>(std::clamp(c, 0.0, 1.0) * 255.0 + 0.5);
}

/// Scene space is Y up; a Z-up motion turns about X (x, y, z) -> (x, z, -y).
Eigen::Vector3d toScene(const Eigen::Vector3d& p, Axis up) {
  switch (up) {
    case Axis::Z:
      return {p.x(), p.z(), -p.y()};
    case Axis::X:
      return {-p.y(), p.x(), p.z()};
    case Axis::Y:
      break;
  }
  return p;
}

vtkSmartPointer<vtkPolyData> makeGlyphInput(bool withDirection) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  poly->SetPoints(points);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colour");
  colours->SetNumberOfComponents(3);
  poly->GetPointData()->AddArray(colours);
  vtkNew<vtkFloatArray> scale;
  scale->SetName("scale");
  scale->SetNumberOfComponents(withDirection ? 3 : 1);
  poly->GetPointData()->AddArray(scale);
  if (withDirection) {
    vtkNew<vtkFloatArray> direction;
    direction->SetName("direction");
    direction->SetNumberOfComponents(3);
    poly->GetPointData()->AddArray(direction);
  }
  return poly;
}

vtkSmartPointer<vtkActor> makeGlyphActor(vtkPolyData* input, vtkAlgorithm* source,
                                         bool withDirection) {
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(input);
  mapper->SetSourceConnection(source->GetOutputPort());
  mapper->SetScaleArray("scale");
  mapper->SetScaleMode(withDirection ? vtkGlyph3DMapper::SCALE_BY_COMPONENTS
                                     : vtkGlyph3DMapper::SCALE_BY_MAGNITUDE);
  mapper->ScalingOn();
  if (withDirection) {
    mapper->SetOrientationArray("direction");
    mapper->SetOrientationModeToDirection();
    mapper->OrientOn();
  } else {
    mapper->OrientOff();
  }
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("colour");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.18);
  actor->GetProperty()->SetDiffuse(0.85);
  actor->GetProperty()->SetSpecular(0.25);
  actor->GetProperty()->SetSpecularPower(30.0);
  return actor;
}

vtkSmartPointer<vtkActor> makeLineActor(vtkPolyData* input) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(input);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLighting(false);
  return actor;
}

void setColour(vtkActor* actor, const Rgb& c) {
  actor->GetProperty()->SetColor(c.r, c.g, c.b);
}

void styleTextActor(vtkTextActor* actor, const Theme& t, double pt, const Rgb& colour, bool bold) {
  vtkTextProperty* prop = actor->GetTextProperty();
  // The charts' font, from its file (VTK's own families are Arial, Courier and Times only).
  const std::string file = figure::fontFile(t.chartFont, bold);
  if (file.empty()) {
    prop->SetFontFamilyAsString(t.fontFamily.c_str());
  } else {
    prop->SetFontFamily(VTK_FONT_FILE);
    prop->SetFontFile(file.c_str());
  }
  prop->SetFontSize(t.fontPx(pt));
  prop->SetColor(colour.r, colour.g, colour.b);
  prop->SetBold(bold ? 1 : 0);
  prop->SetShadow(0);
}

}  // namespace

struct SkeletonView::Character {
  std::string label;
  CharacterStyle style;
  int joints = 0;
  int frames = 0;
  double frameTimeS = 1.0 / 120.0;
  int rootJoint = 0;
  std::vector<int> parents;
  std::vector<int> bones;                           ///< child joints of drawn bones
  std::vector<Eigen::Vector3d> positions;           ///< scene space, frame-major, without shift
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  ///< style offset + lane, set by rebuild()
  /// Turn about the vertical through `pivot` (the start root), set by rebuild(): identity
  /// unless alignStarts turns this character onto the first one's heading.
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  double floorM = 0.0;
  std::optional<FootContacts> contacts;
  std::vector<unsigned char> contactJoint;  ///< per joint: 1 left foot, 2 right foot
  std::optional<MarkerCloud> markers;       ///< a lab capture's markers (setMarkers)

  vtkSmartPointer<vtkPolyData> jointData, boneData, contactData, trailData, pastData;
  vtkSmartPointer<vtkActor> jointActor, boneActor, contactActor, trailActor, pastActor;
  vtkSmartPointer<vtkPolyData> markerData, linkData;
  vtkSmartPointer<vtkActor> markerActor, linkActor;
  vtkSmartPointer<vtkTextActor> labelActor;

  const Eigen::Vector3d& raw(int frame, int joint) const {
    return positions[static_cast<size_t>(frame) * static_cast<size_t>(joints) +
                     static_cast<size_t>(joint)];
  }
  Eigen::Vector3d at(int frame, int joint) const {
    return turn * (raw(frame, joint) - pivot) + pivot + shift;
  }
  /// The horizontal direction the root first travels: towards where it first gets 0.5 m from
  /// its start (a take that starts standing still gets its heading from its first steps).
  std::optional<Eigen::Vector3d> initialHeading() const {
    const Eigen::Vector3d start = raw(0, rootJoint);
    for (int f = 1; f < frames; ++f) {
      Eigen::Vector3d d = raw(f, rootJoint) - start;
      d.y() = 0.0;
      if (d.norm() > 0.5) return d.normalized();
    }
    return std::nullopt;
  }
};

SkeletonView::SkeletonView() {
  caption_ = vtkSmartPointer<vtkTextActor>::New();
  renderer()->AddActor2D(caption_);
}

SkeletonView::~SkeletonView() = default;

int SkeletonView::characterCount() const {
  return static_cast<int>(characters_.size());
}

int SkeletonView::addCharacter(const Motion& motion, CharacterStyle style) {
  if (motion.frameCount() <= 0 || motion.jointCount() <= 0) {
    throw std::invalid_argument("skeleton view: motion '" + motion.source().path +
                                "' has no frames");
  }
  Character c;
  c.style = style;
  c.label = style.label;
  if (c.label.empty()) c.label = std::filesystem::path(motion.source().path).filename().string();
  if (c.label.empty()) c.label = "motion " + std::to_string(characters_.size() + 1);
  c.joints = motion.jointCount();
  c.frames = motion.frameCount();
  c.frameTimeS = motion.frameTimeS() > 0.0 ? motion.frameTimeS() : 1.0 / 120.0;
  const std::vector<Eigen::Vector3d> world = computeAllPositions(motion);
  c.rootJoint = locomotionRootJoint(motion, world);
  c.positions.resize(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    c.positions[i] = toScene(world[i], motion.upAxis());
  }
  for (int j = 0; j < c.joints; ++j) {
    const int parent = motion.skeleton().joint(j).parent;
    c.parents.push_back(parent);
    if (parent < 0) continue;
    // Zero-length bones (CMU's root-to-hip joints, BVH containers) would draw degenerate
    // glyphs; judge by the rest pose.
    if (motion.skeleton().joint(j).restOffsetM.norm() > 1e-4) c.bones.push_back(j);
  }
  // Floor: a low quantile of the per-frame lowest joint (robust to a glitched frame).
  std::vector<double> lows(static_cast<size_t>(c.frames));
  for (int f = 0; f < c.frames; ++f) {
    double low = std::numeric_limits<double>::max();
    for (int j = 0; j < c.joints; ++j) low = std::min(low, c.at(f, j).y());
    lows[static_cast<size_t>(f)] = low;
  }
  const auto q = lows.begin() + static_cast<std::ptrdiff_t>(lows.size() / 50);
  std::nth_element(lows.begin(), q, lows.end());
  c.floorM = *q;
  c.floorM += style.offsetM.y();
  c.shift = style.offsetM;
  c.contactJoint.assign(static_cast<size_t>(c.joints), 0);
  characters_.push_back(std::move(c));
  markDirty();
  return static_cast<int>(characters_.size()) - 1;
}

void SkeletonView::clearCharacters() {
  characters_.clear();
  frame_ = 0;
  markDirty();
}

void SkeletonView::setContacts(int character, const FootContacts& contacts) {
  if (character < 0 || character >= characterCount()) {
    throw std::invalid_argument("skeleton view: no character " + std::to_string(character));
  }
  Character& c = characters_[static_cast<size_t>(character)];
  if (static_cast<int>(contacts.left.size()) != c.frames ||
      static_cast<int>(contacts.right.size()) != c.frames) {
    throw std::invalid_argument("skeleton view: contacts of '" + c.label + "' have " +
                                std::to_string(contacts.left.size()) + "/" +
                                std::to_string(contacts.right.size()) + " frames, expected " +
                                std::to_string(c.frames));
  }
  for (int j : {contacts.leftAnkle, contacts.leftToe, contacts.rightAnkle, contacts.rightToe}) {
    if (j >= c.joints) {
      throw std::invalid_argument("skeleton view: contact joint " + std::to_string(j) +
                                  " outside the skeleton of '" + c.label + "'");
    }
  }
  c.contacts = contacts;
  c.contactJoint.assign(static_cast<size_t>(c.joints), 0);
  for (int j : {contacts.leftAnkle, contacts.leftToe}) {
    if (j >= 0) c.contactJoint[static_cast<size_t>(j)] = 1;
  }
  for (int j : {contacts.rightAnkle, contacts.rightToe}) {
    if (j >= 0) c.contactJoint[static_cast<size_t>(j)] = 2;
  }
  markDirty();
}

void SkeletonView::setMarkers(int character, MarkerCloud cloud) {
  if (character < 0 || character >= characterCount()) {
    throw std::invalid_argument("skeleton view: no character " + std::to_string(character));
  }
  Character& c = characters_[static_cast<size_t>(character)];
  if (cloud.frames != c.frames) {
    throw std::invalid_argument("skeleton view: markers of '" + c.label + "' have " +
                                std::to_string(cloud.frames) + " frames, expected " +
                                std::to_string(c.frames));
  }
  c.markers = std::move(cloud);
  markDirty();
}

int SkeletonView::markerPointCount(int character) const {
  const Character& c = characters_.at(static_cast<size_t>(character));
  return c.markerData ? static_cast<int>(c.markerData->GetNumberOfPoints()) : 0;
}

int SkeletonView::markerLinkCount(int character) const {
  const Character& c = characters_.at(static_cast<size_t>(character));
  // Links count only while drawn (View > Marker Links off removes them from the scene).
  if (!c.linkData || !c.linkActor || !renderer()->HasViewProp(c.linkActor)) return 0;
  return static_cast<int>(c.linkData->GetNumberOfLines());
}

Eigen::Vector3d SkeletonView::drawnMarkerM(int character, int index) const {
  const Character& c = characters_.at(static_cast<size_t>(character));
  if (!c.markerData || index < 0 || index >= c.markerData->GetNumberOfPoints()) {
    throw std::out_of_range("skeleton view: no such marker drawn");
  }
  double p[3];
  c.markerData->GetPoint(index, p);
  return {p[0], p[1], p[2]};
}

void SkeletonView::setOptions(const SkeletonViewOptions& options) {
  options_ = options;
  markDirty();
}

int SkeletonView::frameCount() const {
  if (characters_.empty()) return 0;
  const double dt = frameTimeS();
  int count = 0;
  for (const Character& c : characters_) {
    const double duration = (c.frames - 1) * c.frameTimeS;
    count = std::max(count, static_cast<int>(std::floor(duration / dt + 1e-6)) + 1);
  }
  return count;
}

double SkeletonView::frameTimeS() const {
  return characters_.empty() ? 1.0 / 60.0 : characters_.front().frameTimeS;
}

int SkeletonView::characterFrame(int character, int timelineFrame) const {
  const Character& c = characters_.at(static_cast<size_t>(character));
  const double t = timelineFrame * frameTimeS();
  const int f = static_cast<int>(std::lround(t / c.frameTimeS));
  return std::clamp(f, 0, c.frames - 1);
}

void SkeletonView::setFrame(int frame) {
  frame_ = std::clamp(frame, 0, std::max(0, frameCount() - 1));
  update();
  updateFrame();
}

Eigen::Vector3d SkeletonView::jointPositionM(int character, int joint) const {
  const Character& c = characters_.at(static_cast<size_t>(character));
  if (joint < 0 || joint >= c.joints) throw std::out_of_range("skeleton view: no such joint");
  return c.at(characterFrame(character, frame_), joint);
}

bool SkeletonView::footInContact(int character, Foot foot) const {
  const Character& c = characters_.at(static_cast<size_t>(character));
  if (!c.contacts) return false;
  const int f = characterFrame(character, frame_);
  return c.contacts->flags(foot)[static_cast<size_t>(f)] != 0;
}

Eigen::Vector3d SkeletonView::smoothedRoot(int character, int timelineFrame) const {
  const Character& c = characters_[static_cast<size_t>(character)];
  const int centre = characterFrame(character, timelineFrame);
  const int half =
      std::max(0, static_cast<int>(std::lround(options_.followWindowS / c.frameTimeS)));
  // Clamped window: near the ends it shrinks symmetrically so the mean stays centred.
  const int reach = std::min({half, centre, c.frames - 1 - centre});
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int f = centre - reach; f <= centre + reach; ++f) sum += c.at(f, c.rootJoint);
  return sum / (2 * reach + 1);
}

Eigen::Vector3d SkeletonView::focalPointM() const {
  if (characters_.empty()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  if (options_.followRoot) {
    for (int i = 0; i < characterCount(); ++i) sum += smoothedRoot(i, frame_);
    sum /= characterCount();
    sum.y() = std::max(groundM_ + 0.5, sum.y() - 0.3);  // centre the whole body, not the pelvis
    return sum;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  for (const Character& c : characters_) {
    for (int f = 0; f < c.frames; ++f) {
      lo = lo.cwiseMin(c.at(f, c.rootJoint));
      hi = hi.cwiseMax(c.at(f, c.rootJoint));
    }
  }
  Eigen::Vector3d centre = 0.5 * (lo + hi);
  centre.y() = groundM_ + 0.9;
  return centre;
}

void SkeletonView::rebuild() {
  const Theme& t = theme();
  vtkRenderer* ren = renderer();
  ren->RemoveAllViewProps();
  const Rgb& top = t.sceneBackgroundTop;
  const Rgb& bottom = t.sceneBackgroundBottom;
  ren->GradientBackgroundOn();
  ren->SetBackground(bottom.r, bottom.g, bottom.b);
  ren->SetBackground2(top.r, top.g, top.b);

  groundM_ = 0.0;
  if (!characters_.empty()) {
    groundM_ = std::numeric_limits<double>::max();
    for (const Character& c : characters_) {
      groundM_ = std::min(
          groundM_, c.contacts ? std::min(c.floorM, c.contacts->floorHeightM - 0.03) : c.floorM);
    }
  }
  // The side the camera looks from: perpendicular to the first character's overall travel.
  sideDirection_ = Eigen::Vector3d::UnitZ();
  if (!characters_.empty()) {
    const Character& c = characters_.front();
    Eigen::Vector3d travel = c.at(c.frames - 1, c.rootJoint) - c.at(0, c.rootJoint);
    travel.y() = 0.0;
    if (travel.norm() > 0.3) {
      sideDirection_ = travel.normalized().cross(Eigen::Vector3d::UnitY()).normalized();
    }
  }
  for (size_t i = 0; i < characters_.size(); ++i) {
    Character& c = characters_[i];
    c.shift = c.style.offsetM - options_.laneSpacingM * static_cast<double>(i) * sideDirection_;
    c.turn.setIdentity();
    c.pivot = c.raw(0, c.rootJoint);
    if (options_.alignStarts && i > 0) {
      const Character& first = characters_.front();
      // Same heading: turn about the vertical so that both set off in one direction.
      const std::optional<Eigen::Vector3d> want = first.initialHeading();
      const std::optional<Eigen::Vector3d> have = c.initialHeading();
      if (want && have) {
        const double angle = std::atan2(have->cross(*want).y(), have->dot(*want));
        c.turn = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
      }
      Eigen::Vector3d delta = first.raw(0, first.rootJoint) - c.raw(0, c.rootJoint);
      delta.y() = (first.floorM - first.style.offsetM.y()) - (c.floorM - c.style.offsetM.y());
      c.shift += delta;
    }
  }
  // The floor under everyone, with the shifts applied (floorM was measured unshifted).
  if (!characters_.empty()) {
    groundM_ = std::numeric_limits<double>::max();
    for (const Character& c : characters_) {
      const double floor = c.floorM - c.style.offsetM.y() + c.shift.y();
      groundM_ = std::min(
          groundM_,
          c.contacts ? std::min(floor, c.contacts->floorHeightM + c.shift.y() - 0.03) : floor);
    }
  }
  if (options_.showGrid) buildGround();

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(18);
  sphere->SetPhiResolution(12);
  vtkNew<vtkCylinderSource> cylinder;  // along Y: turn it to X, the glyph's direction axis
  cylinder->SetRadius(1.0);
  cylinder->SetHeight(1.0);
  cylinder->SetResolution(14);
  cylinder->CappingOff();
  vtkNew<vtkTransform> turn;
  turn->RotateZ(-90.0);
  vtkNew<vtkTransformPolyDataFilter> bone;
  bone->SetInputConnection(cylinder->GetOutputPort());
  bone->SetTransform(turn);
  vtkNew<vtkCylinderSource> disc;
  disc->SetRadius(1.0);
  disc->SetHeight(0.004);
  disc->SetResolution(32);

  for (size_t i = 0; i < characters_.size(); ++i) {
    Character& c = characters_[i];
    const Rgb colour = c.style.colour ? *c.style.colour : t.seriesColour(static_cast<int>(i));
    c.jointData = makeGlyphInput(false);
    c.boneData = makeGlyphInput(true);
    c.contactData = makeGlyphInput(false);
    c.jointActor = makeGlyphActor(c.jointData, sphere, false);
    c.boneActor = makeGlyphActor(c.boneData, bone, true);
    c.contactActor = makeGlyphActor(c.contactData, disc, false);
    c.contactActor->GetProperty()->SetLighting(false);
    ren->AddActor(c.jointActor);
    // A marker take's skeleton is its pelvis centre and feet points, no body: no bones.
    if (!c.markers) ren->AddActor(c.boneActor);
    c.markerData = nullptr;
    c.linkData = nullptr;
    if (c.markers) {
      c.markerData = makeGlyphInput(false);
      c.markerActor = makeGlyphActor(c.markerData, sphere, false);
      ren->AddActor(c.markerActor);
      c.linkData = vtkSmartPointer<vtkPolyData>::New();
      vtkNew<vtkPoints> linkPoints;
      c.linkData->SetPoints(linkPoints);
      c.linkData->SetLines(vtkSmartPointer<vtkCellArray>::New());
      c.linkActor = makeLineActor(c.linkData);
      setColour(c.linkActor, colour.mix(t.text, 0.35));
      c.linkActor->GetProperty()->SetLineWidth(t.px(1.5));
      if (options_.showMarkerLinks) ren->AddActor(c.linkActor);
    }
    if (options_.showContacts && c.contacts) ren->AddActor(c.contactActor);

    if (options_.showTrail) {
      const double y = groundM_ + 0.004;
      c.trailData = vtkSmartPointer<vtkPolyData>::New();
      vtkNew<vtkPoints> points;
      for (int f = 0; f < c.frames; ++f) {
        const Eigen::Vector3d p = c.at(f, c.rootJoint);
        points->InsertNextPoint(p.x(), y, p.z());
      }
      c.trailData->SetPoints(points);
      vtkNew<vtkCellArray> line;
      line->InsertNextCell(c.frames);
      for (int f = 0; f < c.frames; ++f) line->InsertCellPoint(f);
      c.trailData->SetLines(line);
      c.trailActor = makeLineActor(c.trailData);
      setColour(c.trailActor, colour.mix(t.ground, 0.6));
      c.trailActor->GetProperty()->SetLineWidth(t.px(1.5));
      c.pastData = vtkSmartPointer<vtkPolyData>::New();
      c.pastData->SetPoints(points);
      c.pastData->SetLines(vtkSmartPointer<vtkCellArray>::New());
      c.pastActor = makeLineActor(c.pastData);
      setColour(c.pastActor, colour);
      c.pastActor->GetProperty()->SetLineWidth(t.px(3.0));
      ren->AddActor(c.trailActor);
      ren->AddActor(c.pastActor);
    }
    c.labelActor = vtkSmartPointer<vtkTextActor>::New();
    styleTextActor(c.labelActor, t, t.legendFontPt, colour.mix(Rgb{0, 0, 0}, 0.15), true);
    c.labelActor->SetInput(("\xe2\x96\xa0 " + c.label).c_str());  // "■ label"
    // Top-left, one line per character: pixel offsets from the viewport's top-left corner, so
    // the spacing follows the font size rather than the window height.
    c.labelActor->GetTextProperty()->SetVerticalJustificationToTop();
    vtkCoordinate* position = c.labelActor->GetPositionCoordinate();
    position->SetCoordinateSystemToViewport();
    vtkNew<vtkCoordinate> corner;
    corner->SetCoordinateSystemToNormalizedViewport();
    corner->SetValue(0.0, 1.0);
    position->SetReferenceCoordinate(corner);
    const double line = 1.6 * t.fontPx(t.legendFontPt);
    position->SetValue(t.px(14.0), -t.px(12.0) - line * static_cast<double>(i));
    if (options_.showLabels) ren->AddActor2D(c.labelActor);
  }
  styleTextActor(caption_, t, t.annotationFontPt, t.text, false);
  if (options_.showLabels) ren->AddActor2D(caption_);
  frame_ = std::clamp(frame_, 0, std::max(0, frameCount() - 1));
  updateFrame();
}

void SkeletonView::buildGround() {
  const Theme& t = theme();
  double x0 = -2, x1 = 2, z0 = -2, z1 = 2;
  if (!characters_.empty()) {
    x0 = z0 = std::numeric_limits<double>::max();
    x1 = z1 = std::numeric_limits<double>::lowest();
    for (const Character& c : characters_) {
      for (int f = 0; f < c.frames; ++f) {
        const Eigen::Vector3d p = c.at(f, c.rootJoint);
        x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
        z0 = std::min(z0, p.z()), z1 = std::max(z1, p.z());
      }
    }
  }
  const double major = 2.0 * options_.gridSpacingM;
  const double margin = 8.0;  // keeps the floor's far edge out of a following camera
  x0 = std::floor((x0 - margin) / major) * major, x1 = std::ceil((x1 + margin) / major) * major;
  z0 = std::floor((z0 - margin) / major) * major, z1 = std::ceil((z1 + margin) / major) * major;

  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(x0, groundM_ - 0.002, z0);
  plane->SetPoint1(x1, groundM_ - 0.002, z0);
  plane->SetPoint2(x0, groundM_ - 0.002, z1);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  groundPlane_ = vtkSmartPointer<vtkActor>::New();
  groundPlane_->SetMapper(planeMapper);
  setColour(groundPlane_, t.ground);
  // Unlit: a lit floor seen at a grazing angle turns dark grey and swallows the grid.
  groundPlane_->GetProperty()->SetLighting(false);

  const auto lines = [&](bool majorLines) {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    const double y = groundM_ + 0.001;
    const auto isMajor = [&](double v) {
      const double k = v / major;
      return std::abs(k - std::round(k)) < 1e-6;
    };
    const auto add = [&](double ax, double az, double bx, double bz) {
      const vtkIdType a = points->InsertNextPoint(ax, y, az);
      const vtkIdType b = points->InsertNextPoint(bx, y, bz);
      cells->InsertNextCell(2);
      cells->InsertCellPoint(a);
      cells->InsertCellPoint(b);
    };
    for (double x = x0; x <= x1 + 1e-9; x += options_.gridSpacingM) {
      if (isMajor(x) == majorLines) add(x, z0, x, z1);
    }
    for (double z = z0; z <= z1 + 1e-9; z += options_.gridSpacingM) {
      if (isMajor(z) == majorLines) add(x0, z, x1, z);
    }
    poly->SetPoints(points);
    poly->SetLines(cells);
    return poly;
  };
  gridMinor_ = makeLineActor(lines(false));
  setColour(gridMinor_, t.gridMinor);
  gridMinor_->GetProperty()->SetLineWidth(t.px(1.0));
  gridMajor_ = makeLineActor(lines(true));
  setColour(gridMajor_, t.gridMajor);
  gridMajor_->GetProperty()->SetLineWidth(t.px(1.4));
  renderer()->AddActor(groundPlane_);
  renderer()->AddActor(gridMinor_);
  renderer()->AddActor(gridMajor_);
}

void SkeletonView::updateFrame() {
  const Theme& t = theme();
  for (size_t i = 0; i < characters_.size(); ++i) {
    Character& c = characters_[i];
    if (c.jointData == nullptr) continue;  // not built yet
    const int f = characterFrame(static_cast<int>(i), frame_);
    const Rgb colour = c.style.colour ? *c.style.colour : t.seriesColour(static_cast<int>(i));
    const Rgb jointColour = colour.mix(Rgb{0, 0, 0}, 0.3);
    const bool leftDown = c.contacts && c.contacts->left[static_cast<size_t>(f)] != 0;
    const bool rightDown = c.contacts && c.contacts->right[static_cast<size_t>(f)] != 0;
    const auto inContact = [&](int joint) {
      const unsigned char side = c.contactJoint[static_cast<size_t>(joint)];
      return options_.showContacts && ((side == 1 && leftDown) || (side == 2 && rightDown));
    };

    vtkPoints* jp = c.jointData->GetPoints();
    auto* jc = vtkUnsignedCharArray::SafeDownCast(c.jointData->GetPointData()->GetArray("colour"));
    auto* js = vtkFloatArray::SafeDownCast(c.jointData->GetPointData()->GetArray("scale"));
    jp->SetNumberOfPoints(c.joints);
    jc->SetNumberOfTuples(c.joints);
    js->SetNumberOfTuples(c.joints);
    for (int j = 0; j < c.joints; ++j) {
      const Eigen::Vector3d p = c.at(f, j);
      jp->SetPoint(j, p.x(), p.y(), p.z());
      const bool down = inContact(j);
      const Rgb& col = down ? t.contact : jointColour;
      const unsigned char rgb[3] = {byte(col.r), byte(col.g), byte(col.b)};
      jc->SetTypedTuple(j, rgb);
      js->SetValue(j, static_cast<float>(t.jointRadiusM * (down ? 1.45 : 1.0)));
    }
    jp->Modified();
    jc->Modified();
    js->Modified();
    c.jointData->Modified();
    if (c.markers && c.markerData) updateMarkers(c, f, colour, leftDown, rightDown);

    vtkPoints* bp = c.boneData->GetPoints();
    auto* bc = vtkUnsignedCharArray::SafeDownCast(c.boneData->GetPointData()->GetArray("colour"));
    auto* bs = vtkFloatArray::SafeDownCast(c.boneData->GetPointData()->GetArray("scale"));
    auto* bd = vtkFloatArray::SafeDownCast(c.boneData->GetPointData()->GetArray("direction"));
    const auto nb = static_cast<vtkIdType>(c.bones.size());
    bp->SetNumberOfPoints(nb);
    bc->SetNumberOfTuples(nb);
    bs->SetNumberOfTuples(nb);
    bd->SetNumberOfTuples(nb);
    for (vtkIdType b = 0; b < nb; ++b) {
      const int child = c.bones[static_cast<size_t>(b)];
      const int parent = c.parents[static_cast<size_t>(child)];
      const Eigen::Vector3d a = c.at(f, parent);
      const Eigen::Vector3d z = c.at(f, child);
      const Eigen::Vector3d mid = 0.5 * (a + z);
      const Eigen::Vector3d d = z - a;
      const double length = d.norm();
      bp->SetPoint(b, mid.x(), mid.y(), mid.z());
      // The bone of a planted foot (ankle to toe and beyond) takes the contact colour.
      const Rgb& col = inContact(parent) ? t.contact : colour;
      const unsigned char rgb[3] = {byte(col.r), byte(col.g), byte(col.b)};
      bc->SetTypedTuple(b, rgb);
      const float s[3] = {static_cast<float>(length), static_cast<float>(t.boneRadiusM),
                          static_cast<float>(t.boneRadiusM)};
      bs->SetTypedTuple(b, s);
      const Eigen::Vector3d u =
          length > 1e-9 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::UnitX();
      const float dir[3] = {static_cast<float>(u.x()), static_cast<float>(u.y()),
                            static_cast<float>(u.z())};
      bd->SetTypedTuple(b, dir);
    }
    bp->Modified();
    bc->Modified();
    bs->Modified();
    bd->Modified();
    c.boneData->Modified();

    vtkPoints* cp = c.contactData->GetPoints();
    auto* cc =
        vtkUnsignedCharArray::SafeDownCast(c.contactData->GetPointData()->GetArray("colour"));
    auto* cs = vtkFloatArray::SafeDownCast(c.contactData->GetPointData()->GetArray("scale"));
    cp->SetNumberOfPoints(0);
    cc->SetNumberOfTuples(0);
    cs->SetNumberOfTuples(0);
    if (c.contacts && options_.showContacts) {
      const FootContacts& fc = *c.contacts;
      const double support = fc.supportHeightM.size() == static_cast<size_t>(c.frames)
                                 ? fc.supportHeightM[static_cast<size_t>(f)] - fc.floorHeightM
                                 : 0.0;
      const auto footprint = [&](int ankle, int toe) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        int n = 0;
        for (int j : {ankle, toe}) {
          if (j >= 0) p += c.at(f, j), ++n;
        }
        if (n == 0) return;
        p /= n;
        // On stairs the foot stands on a raised level: draw the print there.
        p.y() = groundM_ + std::max(0.0, support) + 0.003;
        cp->InsertNextPoint(p.x(), p.y(), p.z());
        const unsigned char rgb[3] = {byte(t.contact.r), byte(t.contact.g), byte(t.contact.b)};
        cc->InsertNextTypedTuple(rgb);
        cs->InsertNextValue(static_cast<float>(t.contactMarkerRadiusM));
      };
      if (leftDown) footprint(fc.leftAnkle, fc.leftToe);
      if (rightDown) footprint(fc.rightAnkle, fc.rightToe);
    }
    cp->Modified();
    cc->Modified();
    cs->Modified();
    c.contactData->Modified();

    if (c.pastData) {
      vtkNew<vtkCellArray> past;
      past->InsertNextCell(f + 1);
      for (int k = 0; k <= f; ++k) past->InsertCellPoint(k);
      c.pastData->SetLines(past);
      c.pastData->Modified();
    }
  }
  if (!characters_.empty()) {
    char caption[160];
    const Character& first = characters_.front();
    const bool contacts = first.contacts && options_.showContacts;
    std::snprintf(caption, sizeof caption, "frame %d / %d    t = %.3f s%s", frame_,
                  std::max(0, frameCount() - 1), frame_ * frameTimeS(),
                  contacts ? "    contacts shown in orange" : "");
    // A narrow frame with print-sized type (a column-wide figure) gets the short caption
    // rather than one that runs off the picture (about 0.56 em per character).
    vtkRenderWindow* window = renderer()->GetRenderWindow();
    const int widthPx = window != nullptr ? window->GetSize()[0] : 0;
    const double fontPx = theme().fontPx(theme().annotationFontPt);
    if (widthPx > 0 && 0.56 * fontPx * std::strlen(caption) > 0.95 * widthPx) {
      std::snprintf(caption, sizeof caption, "frame %d/%d  %.2f s%s", frame_,
                    std::max(0, frameCount() - 1), frame_ * frameTimeS(),
                    contacts ? "  contact: orange" : "");
    }
    caption_->SetInput(caption);
    caption_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    caption_->SetPosition(0.015, 0.02);
  }
  updateCamera();
}

void SkeletonView::updateMarkers(Character& c, int f, const Rgb& colour, bool leftDown,
                                 bool rightDown) {
  const Theme& t = theme();
  const MarkerCloud& cloud = *c.markers;
  vtkPoints* mp = c.markerData->GetPoints();
  auto* mc = vtkUnsignedCharArray::SafeDownCast(c.markerData->GetPointData()->GetArray("colour"));
  auto* ms = vtkFloatArray::SafeDownCast(c.markerData->GetPointData()->GetArray("scale"));
  mp->SetNumberOfPoints(0);
  mc->SetNumberOfTuples(0);
  ms->SetNumberOfTuples(0);
  // The markers the analysis reads stand out: the pelvis markers in the character's colour,
  // each foot's heel and toe markers in it too, or in the contact colour while the foot is
  // down; every other marker is smaller and paler. Size tells them apart without colour.
  const Rgb other = colour.mix(Rgb{1, 1, 1}, 0.45);
  const Rgb role = colour.mix(Rgb{0, 0, 0}, 0.2);
  std::vector<vtkIdType> drawn(static_cast<size_t>(cloud.markerCount()), -1);
  for (int m = 0; m < cloud.markerCount(); ++m) {
    if (!cloud.isValid(f, m)) continue;  // a gap: nothing to draw, never the origin
    const Eigen::Vector3d p = c.turn * (cloud.position(f, m) - c.pivot) + c.pivot + c.shift;
    drawn[static_cast<size_t>(m)] = mp->InsertNextPoint(p.x(), p.y(), p.z());
    const MarkerRoleKind kind = cloud.roles[static_cast<size_t>(m)];
    const bool down = options_.showContacts && ((kind == MarkerRoleKind::LeftFoot && leftDown) ||
                                                (kind == MarkerRoleKind::RightFoot && rightDown));
    const Rgb& col = down ? t.contact : kind == MarkerRoleKind::Other ? other : role;
    const unsigned char rgb[3] = {byte(col.r), byte(col.g), byte(col.b)};
    mc->InsertNextTypedTuple(rgb);
    const double radius = kind == MarkerRoleKind::Other ? 0.55 : (down ? 1.05 : 0.85);
    ms->InsertNextValue(static_cast<float>(t.jointRadiusM * radius));
  }
  mp->Modified();
  mc->Modified();
  ms->Modified();
  c.markerData->Modified();

  vtkNew<vtkCellArray> lines;
  vtkPoints* lp = c.linkData->GetPoints();
  lp->SetNumberOfPoints(0);
  for (const auto& [a, b] : cloud.links) {
    const vtkIdType ia = drawn[static_cast<size_t>(a)], ib = drawn[static_cast<size_t>(b)];
    if (ia < 0 || ib < 0) continue;  // a link to a gap is not drawn
    double pa[3], pb[3];
    mp->GetPoint(ia, pa);
    mp->GetPoint(ib, pb);
    lines->InsertNextCell(2);
    lines->InsertCellPoint(lp->InsertNextPoint(pa));
    lines->InsertCellPoint(lp->InsertNextPoint(pb));
  }
  lp->Modified();
  c.linkData->SetLines(lines);
  c.linkData->Modified();
}

void SkeletonView::updateCamera() {
  vtkCamera* camera = renderer()->GetActiveCamera();
  const Eigen::Vector3d focal = focalPointM();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  const double az = options_.azimuthDeg * kPi / 180.0;
  const double el = options_.elevationDeg * kPi / 180.0;
  // Rotate the side direction about the up axis by the azimuth.
  const Eigen::Vector3d side = Eigen::AngleAxisd(az, up) * sideDirection_;
  double distance = options_.distanceM;
  if (distance <= 0.0) {
    // Fit: the characters' spread along the screen's horizontal plus room for a stride.
    const Eigen::Vector3d across = up.cross(side).normalized();
    double lo = 0.0, hi = 0.0;
    for (size_t i = 0; i < characters_.size(); ++i) {
      const double s = characters_[i].style.offsetM.dot(across);
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
    // Lab captures alone come closer: their markers are centimetres apart, and a lab's
    // walkway capture is a few strides long (a skeleton keeps the room for a stride).
    const bool markersOnly = !characters_.empty() &&
                             std::all_of(characters_.begin(), characters_.end(),
                                         [](const Character& c) { return c.markers.has_value(); });
    distance = (markersOnly ? 4.0 : 4.5) + 1.1 * (hi - lo);
    if (!options_.followRoot && !characters_.empty()) {
      double pathLo = std::numeric_limits<double>::max(),
             pathHi = std::numeric_limits<double>::lowest();
      for (const Character& c : characters_) {
        for (int f = 0; f < c.frames; ++f) {
          const double s = c.at(f, c.rootJoint).dot(across);
          pathLo = std::min(pathLo, s), pathHi = std::max(pathHi, s);
        }
      }
      distance =
          std::max(distance, 1.2 * (pathHi - pathLo + 1.5) / (2.0 * std::tan(15.0 * kPi / 180.0)));
    }
  }
  const Eigen::Vector3d eye = focal + distance * (std::cos(el) * side + std::sin(el) * up);
  camera->SetFocalPoint(focal.x(), focal.y(), focal.z());
  camera->SetPosition(eye.x(), eye.y(), eye.z());
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  renderer()->ResetCameraClippingRange();
}

}  // namespace stepgraph::views
