// Marking ends: which ends of a frame's detections are paint (not view cuts), and how they
// are matched to the free ends of the map. Expected values are worked out by hand below.
#include "lanegeo/core/marking_ends.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lanegeo::core {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A frame whose extent is min x = 3, max x = 30, max |y| = 5 (set by the solid line L0):
// with edge_margin_m = 1 an end is used only if 4 < x < 29 and |y| < 4.
struct Frame6 {
  std::vector<Polyline2> lines{
      {{3.0, 5.0}, {30.0, 5.0}},                 // L0 solid: both ends on the extent (cut)
      {{10.0, -1.75}, {13.0, -1.75}},            // L1 dash: both ends inside
      {{3.5, 0.0}, {6.5, 0.0}},                  // L2 dash: front x 3.5 < 4 (cut), back inside
      {{20.0, 0.6}, {20.5, 0.6}},                // L3 dash: 0.5 m < min_polyline_length_m
                                                 // (0.6 m beside L2's line: L2 does not face it)
      {{15.0, 1.0}, {18.0, 1.0}},                // L4 Unknown type
      {{22.0, -4.2}, {24.0, -4.2}, {26.0, -2.2}},  // L5 solid: front |y| 4.2 > 4 (cut)
      {{12.0, 2.0}}};                            // L6: a single point, no ends
  std::vector<MarkingType> types{MarkingType::Solid,   MarkingType::Dashed, MarkingType::Dashed,
                                 MarkingType::Dashed,  MarkingType::Unknown, MarkingType::Solid,
                                 MarkingType::Dashed};
};

void expectEnd(const MarkingEnd& e, Eigen::Vector2d pos, Eigen::Vector2d out, MarkingType type) {
  EXPECT_NEAR((e.position - pos).norm(), 0.0, 1e-12) << e.position.transpose();
  EXPECT_NEAR((e.outward - out).norm(), 0.0, 1e-12) << e.outward.transpose();
  EXPECT_EQ(e.type, type);
}

TEST(DetectedEnds, ViewCutsShortAndUntypedLinesGiveNoEnds) {
  const Frame6 f;
  const std::vector<MarkingEnd> ends = detectedEnds(f.lines, f.types, MarkingEndConfig{});
  ASSERT_EQ(ends.size(), 4U);
  expectEnd(ends[0], {10.0, -1.75}, {-1.0, 0.0}, MarkingType::Dashed);  // L1 front
  expectEnd(ends[1], {13.0, -1.75}, {1.0, 0.0}, MarkingType::Dashed);   // L1 back
  expectEnd(ends[2], {6.5, 0.0}, {1.0, 0.0}, MarkingType::Dashed);      // L2 back
  // L5 back: last segment (24, -4.2) -> (26, -2.2), direction (2, 2) / |(2, 2)|.
  expectEnd(ends[3], {26.0, -2.2}, {std::sqrt(0.5), std::sqrt(0.5)}, MarkingType::Solid);
}

TEST(DetectedEnds, UnknownTypeGivesEndsWhenNotRequiredKnown) {
  const Frame6 f;
  MarkingEndConfig cfg;
  cfg.require_known_type = false;
  const std::vector<MarkingEnd> ends = detectedEnds(f.lines, f.types, cfg);
  ASSERT_EQ(ends.size(), 6U);  // + L4 front (15, 1) and back (18, 1), after L3's none
  expectEnd(ends[3], {15.0, 1.0}, {-1.0, 0.0}, MarkingType::Unknown);
  expectEnd(ends[4], {18.0, 1.0}, {1.0, 0.0}, MarkingType::Unknown);
  // Types missing at the end of the list count as Unknown: only L0's type given -> L1..L5
  // are Unknown; required known -> nothing (L0's ends are cut).
  EXPECT_TRUE(detectedEnds(f.lines, {MarkingType::Solid}, MarkingEndConfig{}).empty());
}

TEST(DetectedEnds, MarginAndLengthThresholdsAndDisabled) {
  const Frame6 f;
  MarkingEndConfig cfg;
  cfg.edge_margin_m = 0.4;  // 3.4 < x < 29.6, |y| < 4.6: L2 front (3.5) and L5 front (4.2) count
  EXPECT_EQ(detectedEnds(f.lines, f.types, cfg).size(), 6U);
  cfg.edge_margin_m = 1.0;
  cfg.min_polyline_length_m = 0.4;  // L3 (0.5 m, at x 20-20.5, y 0.6) now gives both ends
  EXPECT_EQ(detectedEnds(f.lines, f.types, cfg).size(), 6U);
  cfg.min_polyline_length_m = 3.5;  // L1, L2 (3 m) too short; L5 (2 + 2.83 m) remains
  EXPECT_EQ(detectedEnds(f.lines, f.types, cfg).size(), 1U);
  cfg = MarkingEndConfig{};
  cfg.enabled = false;
  EXPECT_TRUE(detectedEnds(f.lines, f.types, cfg).empty());
}

// Vehicle at (100, 50) heading north (yaw pi/2): vehicle (x, y) -> world (100 - y, 50 + x),
// outward (1, 0) -> (0, 1). The detected dash (10, -1.75)-(13, -1.75) is in the world at
// (101.75, 60)-(101.75, 63).
const Pose2 kPose{100.0, 50.0, kPi / 2.0};
const MarkingEnd kFront{{10.0, -1.75}, {-1.0, 0.0}, MarkingType::Dashed};
const MarkingEnd kBack{{13.0, -1.75}, {1.0, 0.0}, MarkingType::Dashed};

MapMarking dash(std::uint64_t id, Eigen::Vector2d a, Eigen::Vector2d b,
                MarkingType type = MarkingType::Dashed) {
  return {id, type, {a, b}};
}

TEST(MatchEnds, BothEndsOfADashMatchTheMapDashInTheWorld) {
  // Map dash 0.5 m further north than detected: each end 0.5 m from its map end.
  const auto map = LaneMap::build({dash(1, {101.75, 60.5}, {101.75, 63.5})});
  const std::vector<EndMatch> m = matchEnds({kFront, kBack}, kPose, *map, MarkingEndConfig{});
  ASSERT_EQ(m.size(), 2U);
  EXPECT_NEAR((m[0].detection - kFront.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m[0].landmark - Eigen::Vector2d(101.75, 60.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m[1].detection - kBack.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m[1].landmark - Eigen::Vector2d(101.75, 63.5)).norm(), 0.0, 1e-12);
  // max_per_frame = 1: the first end only.
  MarkingEndConfig one;
  one.max_per_frame = 1;
  const std::vector<EndMatch> first = matchEnds({kFront, kBack}, kPose, *map, one);
  ASSERT_EQ(first.size(), 1U);
  EXPECT_NEAR((first[0].landmark - Eigen::Vector2d(101.75, 60.5)).norm(), 0.0, 1e-12);
  one = MarkingEndConfig{};
  one.enabled = false;
  EXPECT_TRUE(matchEnds({kFront, kBack}, kPose, *map, one).empty());
}

TEST(MatchEnds, RadiusBoundsTheDistance) {
  // Detected front at world (101.75, 60). Map dash front 1.9 m north: matched; 2.1 m: not.
  const auto near = LaneMap::build({dash(1, {101.75, 61.9}, {101.75, 64.9})});
  EXPECT_EQ(matchEnds({kFront}, kPose, *near, MarkingEndConfig{}).size(), 1U);
  const auto far = LaneMap::build({dash(1, {101.75, 62.1}, {101.75, 65.1})});
  EXPECT_TRUE(matchEnds({kFront}, kPose, *far, MarkingEndConfig{}).empty());
  MarkingEndConfig wide;
  wide.match_radius_m = 2.5;
  EXPECT_EQ(matchEnds({kFront}, kPose, *far, wide).size(), 1U);
}

TEST(MatchEnds, OutwardDirectionsMustAgree) {
  // Map dash ending at (101.75, 60) with outward rotated by a from south: cos a vs 0.8.
  const auto rotatedDash = [](double a) {  // dash from the end 3 m back along -outward
    const Eigen::Vector2d end(101.75, 60.0), out(std::sin(a), -std::cos(a));
    return LaneMap::build({dash(1, end - 3.0 * out, end)});
  };
  EXPECT_EQ(matchEnds({kFront}, kPose, *rotatedDash(30.0 * kPi / 180.0), {}).size(), 1U);  // 0.866
  EXPECT_TRUE(matchEnds({kFront}, kPose, *rotatedDash(45.0 * kPi / 180.0), {}).empty());  // 0.707
  // The map's back end (outward north) near the detected front (outward south): no match.
  const auto behind = LaneMap::build({dash(1, {101.75, 57.5}, {101.75, 60.5})});
  EXPECT_TRUE(matchEnds({kFront}, kPose, *behind, MarkingEndConfig{}).empty());
}

TEST(MatchEnds, TypesMustBeCompatibleAndEndsFree) {
  const auto map = LaneMap::build({dash(1, {101.75, 60.5}, {101.75, 63.5})});
  MarkingEnd solid = kFront;
  solid.type = MarkingType::Solid;  // a solid detection never matches a Dashed map end
  EXPECT_TRUE(matchEnds({solid}, kPose, *map, MarkingEndConfig{}).empty());
  MarkingEnd untyped = kFront;
  untyped.type = MarkingType::Unknown;
  EXPECT_EQ(matchEnds({untyped}, kPose, *map, MarkingEndConfig{}).size(), 1U);
  // A 20 m Dashed marking (> max_dash_length_m 15) has no free end: same front, no match.
  const auto whole = LaneMap::build({dash(1, {101.75, 60.5}, {101.75, 80.5})});
  ASSERT_FALSE(whole->endsOf(0)[0].free);
  EXPECT_TRUE(matchEnds({kFront}, kPose, *whole, MarkingEndConfig{}).empty());
}

TEST(MatchEnds, ASecondCandidateWithinTheMarginIsAmbiguous) {
  // Detected front at (101.75, 60), outward south. Dash A: front 0.5 m away. Dash B beside
  // it (x + dx): front at distance dx. Margin 0.5: dx = 0.8 < 0.5 + 0.5 -> ambiguous;
  // dx = 1.2 >= 1.0 -> A. The dashes are 0.8 m apart, more than end_join_radius_m 0.3.
  const auto twoDashes = [](double dx) {
    return LaneMap::build({dash(1, {101.75, 60.5}, {101.75, 63.5}),
                           dash(2, {101.75 + dx, 60.0}, {101.75 + dx, 63.0})});
  };
  EXPECT_TRUE(matchEnds({kFront}, kPose, *twoDashes(0.8), MarkingEndConfig{}).empty());
  const std::vector<EndMatch> m = matchEnds({kFront}, kPose, *twoDashes(1.2), MarkingEndConfig{});
  ASSERT_EQ(m.size(), 1U);
  EXPECT_NEAR((m[0].landmark - Eigen::Vector2d(101.75, 60.5)).norm(), 0.0, 1e-12);
  MarkingEndConfig narrow;
  narrow.ambiguity_margin_m = 0.2;  // 0.8 >= 0.5 + 0.2: A again
  EXPECT_EQ(matchEnds({kFront}, kPose, *twoDashes(0.8), narrow).size(), 1U);
}


// Occlusions. The frame's extent is set by two solid lines at y = ±5 from x = 3 to 30
// (their ends are view cuts); everything below lies on the dashed line y = -1.75.
std::vector<Polyline2> withFrame(std::vector<Polyline2> lines) {
  lines.insert(lines.begin(), {{{3.0, 5.0}, {30.0, 5.0}}, {{3.0, -5.0}, {30.0, -5.0}}});
  return lines;
}
std::vector<MarkingType> typesFor(const std::vector<Polyline2>& lines) {
  std::vector<MarkingType> t(lines.size(), MarkingType::Dashed);
  t[0] = t[1] = MarkingType::Solid;
  return t;
}
Polyline2 piece(double x0, double x1, double y = -1.75) { return {{x0, y}, {x1, y}}; }

TEST(DetectedEnds, CollinearPiecesAcrossAGapFaceEachOther) {
  // Pieces [10, 12] and [20, 22]: 12 (outward +x) faces 20 (outward -x) 8 m ahead, on the
  // line. A piece 0.5 m beside the line ([14, 16] at y = -1.25) does not face anything.
  const auto lines = withFrame({piece(10.0, 12.0), piece(20.0, 22.0), piece(14.0, 16.0, -1.25)});
  const std::vector<MarkingEnd> ends = detectedEnds(lines, typesFor(lines), MarkingEndConfig{});
  ASSERT_EQ(ends.size(), 6U);
  EXPECT_EQ(ends[0].facing, kNoFacingEnd);  // 10: nothing behind it
  EXPECT_EQ(ends[1].facing, 2U);            // 12 -> 20
  EXPECT_EQ(ends[2].facing, 1U);            // 20 -> 12
  EXPECT_EQ(ends[3].facing, kNoFacingEnd);  // 22
  EXPECT_EQ(ends[4].facing, kNoFacingEnd);  // 14 at y = -1.25: 0.5 m off the line (> 0.3)
  EXPECT_EQ(ends[5].facing, kNoFacingEnd);
  MarkingEndConfig short_gap;
  short_gap.continuation_max_gap_m = 7.0;  // 8 m apart: not a continuation any more
  for (const MarkingEnd& e : detectedEnds(lines, typesFor(lines), short_gap))
    EXPECT_EQ(e.facing, kNoFacingEnd);
}

TEST(DetectedEnds, AnEndFacingAnUnusablePieceIsDropped) {
  // [10, 14.5] and the 0.5 m sliver [15.5, 16] (shorter than min_polyline_length_m): the end
  // at 14.5 cannot be checked against the gap after it, so it is not used; 10 is.
  auto lines = withFrame({piece(10.0, 14.5), piece(15.5, 16.0)});
  std::vector<MarkingEnd> ends = detectedEnds(lines, typesFor(lines), MarkingEndConfig{});
  ASSERT_EQ(ends.size(), 1U);
  expectEnd(ends[0], {10.0, -1.75}, {-1.0, 0.0}, MarkingType::Dashed);
  // The same with an untyped second piece of usable length.
  lines = withFrame({piece(10.0, 14.5), piece(15.5, 18.0)});
  std::vector<MarkingType> types = typesFor(lines);
  types[3] = MarkingType::Unknown;
  ends = detectedEnds(lines, types, MarkingEndConfig{});
  ASSERT_EQ(ends.size(), 1U);
  EXPECT_NEAR(ends[0].position.x(), 10.0, 1e-12);
}

TEST(DetectedEnds, ADashPartlyOutsideTheViewGivesOnlyItsInnerEnd) {
  // [27, 30] runs to the far edge (x 30 = max x): only 27 is an end. A line from (12, -2.5)
  // to (14, -5) reaches the lateral extent |y| = 5: only (12, -2.5) is an end.
  const auto lines = withFrame({piece(27.0, 30.0), {{12.0, -2.5}, {14.0, -5.0}}});
  const std::vector<MarkingEnd> ends = detectedEnds(lines, typesFor(lines), MarkingEndConfig{});
  ASSERT_EQ(ends.size(), 2U);
  EXPECT_NEAR((ends[0].position - Eigen::Vector2d(27.0, -1.75)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((ends[1].position - Eigen::Vector2d(12.0, -2.5)).norm(), 0.0, 1e-12);
}

// Vehicle at the origin; map dashes on y = -1.75.
const Pose2 kOrigin{0.0, 0.0, 0.0};

TEST(MatchEnds, AnOcclusionGapThatTheMapDoesNotHaveIsNotUsed) {
  // Map dashes [10, 13] and [19, 22] (3 m dashes, 6 m gap). An occlusion hides [12, 20]:
  // pieces [10, 12] and [20, 22]. Alone, the cut ends 12 and 20 would match the map ends 13
  // and 19 (1 m away, inside match_radius_m). Across the gap: detected 8 m, map 6 m,
  // |8 - 6| > gap_tolerance_m 0.5 -> neither is used; the true ends 10 and 22 are.
  const auto map = LaneMap::build({dash(1, {10.0, -1.75}, {13.0, -1.75}), dash(2, {19.0, -1.75}, {22.0, -1.75})});
  const auto lines = withFrame({piece(10.0, 12.0), piece(20.0, 22.0)});
  const std::vector<MarkingEnd> ends = detectedEnds(lines, typesFor(lines), MarkingEndConfig{});
  ASSERT_EQ(ends.size(), 4U);
  const std::vector<EndMatch> m = matchEnds(ends, kOrigin, *map, MarkingEndConfig{});
  ASSERT_EQ(m.size(), 2U);
  EXPECT_NEAR((m[0].landmark - Eigen::Vector2d(10.0, -1.75)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m[1].landmark - Eigen::Vector2d(22.0, -1.75)).norm(), 0.0, 1e-12);
  // Without the pair (each end on its own, as before): all four match.
  std::vector<MarkingEnd> alone = ends;
  for (MarkingEnd& e : alone) e.facing = kNoFacingEnd;
  EXPECT_EQ(matchEnds(alone, kOrigin, *map, MarkingEndConfig{}).size(), 4U);
}

TEST(MatchEnds, AGapAsLongAsTheMapsIsUsed) {
  // Map dashes [10, 13], [18, 21], [26, 29]; the middle one is missed by the detector:
  // pieces [10, 13] and [26, 29] face each other across 13 m, and the map's ends 13 and 26
  // are 13 m apart too: all four ends are used.
  const auto map = LaneMap::build({dash(1, {10.0, -1.75}, {13.0, -1.75}), dash(2, {18.0, -1.75}, {21.0, -1.75}),
                                   dash(3, {26.0, -1.75}, {29.0, -1.75})});
  auto lines = withFrame({piece(10.0, 13.0), piece(26.0, 28.5)});
  const std::vector<MarkingEnd> ends = detectedEnds(lines, typesFor(lines), MarkingEndConfig{});
  ASSERT_EQ(ends.size(), 4U);
  EXPECT_EQ(ends[1].facing, 2U);
  // 28.5 is 0.5 m short of the map's 29 (matched within the radius); the gap is exact.
  EXPECT_EQ(matchEnds(ends, kOrigin, *map, MarkingEndConfig{}).size(), 4U);
  // A tolerance below the 0.3 m the detected gap is off by drops the pair.
  lines = withFrame({piece(10.0, 13.0), piece(26.3, 28.5)});
  const std::vector<MarkingEnd> off = detectedEnds(lines, typesFor(lines), MarkingEndConfig{});
  MarkingEndConfig strict;
  strict.gap_tolerance_m = 0.2;
  EXPECT_EQ(matchEnds(off, kOrigin, *map, strict).size(), 2U);
  EXPECT_EQ(matchEnds(off, kOrigin, *map, MarkingEndConfig{}).size(), 4U);
}

}  // namespace
}  // namespace lanegeo::core
