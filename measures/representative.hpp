// Representative functions of a joint seen by one camera: the 1D functions
// whose states (signs of velocity and acceleration) the view-invariance
// measure compares across viewpoints (the paper's "View-Invariance").
//
// EXTERNAL: the curvature of the joint's projected 2D trajectory
// (x(t), y(t)). The paper calls it the "spatio-temporal curvature" of the 2D
// trajectory without a formula; the term (Rao and Shah's view-invariant
// action representation) is the curvature of the space-time curve
// (x(t), y(t), c·t):
//     κ = sqrt(A² + B² + C²) / (x'² + y'² + c²)^{3/2},
//     A = −c·y'',  B = c·x'',  C = x'y'' − y'x''
// (the cross product of (x', y', c) and (x'', y'', 0) over the speed cubed).
// That is the default, `CurvatureKind::spatio_temporal`; it is unsigned and
// defined everywhere, also where the point stops in the image (κ = |a|/c²
// there, where planar curvature divides by zero). The time axis needs a
// scale c (image units per second); by default c is the mean image speed of
// the trajectory in that view, so κ does not depend on the focal length nor
// the camera's distance (scaling the image by s scales κ by 1/s, which
// leaves every state as it was). `CurvatureKind::planar` is the signed
// curvature of the plane curve, C / (x'² + y'²)^{3/2}.
//
//   Derivatives: x and y are first low-passed (analyzer/lowpass.hpp, the
//   analyzer's filter, default 4 Hz; `lowpass = nullopt` turns it off), then
//   differentiated by analyzer/derivatives.hpp: central differences per frame
//   (x[k+1] − x[k−1]) / 2 and x[k+1] − 2x[k] + x[k−1], scaled by the rate;
//   the two end frames take one-sided differences (derivatives.hpp).
//
// INTERNAL: the 2D angle at the joint between the projections of its two
// adjacent limb axes, the segments from the joint to the proximal point (its
// parent) and to the distal point (its child): with u = P(proximal) − P(joint)
// and w = P(distal) − P(joint), in degrees,
//   `AngleKind::interior` (default): atan2(|u × w|, u · w) in [0°, 180°] —
//       unsigned, so the mirror views (a camera and the one opposite it) see
//       the same angle; a straight limb is 180°;
//   `AngleKind::signed_unwrapped`: atan2(u × w, u · w), unwrapped frame to
//       frame (each value moved by whole turns to lie within 180° of the
//       previous one); its sign flips between mirror views.
// A planar limb seen face-on (its plane parallel to the image plane) projects
// by a uniform scaling, so the interior angle is the 3D angle exactly.
//
// DEGENERATE frames: where the function says nothing reliable about the
// movement in that view. They are marked, and the view-invariance measure
// leaves them out at that instant (view_invariance.hpp). Values at
// degenerate frames are whatever the formula gives, NaN where it gives
// nothing (a point behind the camera, a zero-length axis).
//   - any point of the function behind the camera (depth <= 0; camera_ring.hpp);
//   - external, planar curvature: the image speed below
//     `min_speed_ratio` × the mean image speed (curvature is 0/0 at a stop);
//     a trajectory with mean image speed 0 (the point does not move in the
//     image) is degenerate at every frame, for either kind;
//   - internal: a limb axis foreshortened to less than `min_axis_ratio` of its
//     length (|projected axis| / (f · |3D axis| / depth of the joint) — about
//     the sine of the angle between the limb and the view ray: the limb is
//     (nearly) aligned with the view ray); or, for the interior angle, the two
//     projected axes within `collinear_degrees` of collinear (angle < δ or
//     > 180° − δ): there the unsigned angle folds (it bounces off 0° or 180°
//     where the signed angle passes through), so its extremum is an artifact
//     of the view — the paper's "degenerate viewpoints ... where the sides of
//     a joint angle tend to be aligned".
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "analyzer/lowpass.hpp"
#include "measures/camera_ring.hpp"
#include "runtime/clip.hpp"
#include "runtime/forward_kinematics.hpp"

namespace hal::measures {

// A 1D function of time seen from one viewpoint, one value per frame.
struct ViewFunction {
    std::vector<double> values;
    std::vector<bool> degenerate;  // same length as values
};

enum class CurvatureKind { spatio_temporal, planar };

struct CurvatureOptions {
    CurvatureKind kind = CurvatureKind::spatio_temporal;
    double time_scale = 0;  // c, image units per second; 0: the view's mean image speed
    std::optional<analyzer::LowpassOptions> lowpass = analyzer::LowpassOptions{};  // on x and y
    double min_speed_ratio = 0.05;  // planar only: slower frames are degenerate
};

// The external representative function of `trajectory` (sampled at `rate`
// Hz) in `camera`. Frames behind the camera are degenerate; for the
// derivatives their image is bridged linearly between the nearest frames in
// front (held beyond the first and last). Contract: rate > 0. Empty
// trajectory: empty result.
ViewFunction external_function(const Camera& camera, const Trajectory& trajectory, double rate,
                               const CurvatureOptions& options = {});

enum class AngleKind { interior, signed_unwrapped };

struct AngleOptions {
    AngleKind kind = AngleKind::interior;
    double min_axis_ratio = 0.1;    // foreshortening below this: degenerate (axis within ~5.7° of the view ray)
    double collinear_degrees = 2;   // interior angle within this of 0° or 180°: degenerate
};

// The three points of a joint angle: the joint and its two neighbours along
// the limb.
struct Limb {
    Trajectory proximal, joint, distal;  // equal lengths
};

// The internal representative function of `limb` in `camera`.
ViewFunction internal_function(const Camera& camera, const Limb& limb, const AngleOptions& options = {});

// Where a joint's limb points come from in a skeleton: the joint, its parent
// (proximal) and its only child (distal), or its end site when it has no
// child. nullopt for the root, an unknown name, or a joint with several
// children (say which one with `child`). For CMU ASF skeletons a joint sits
// at its bone's start: lfemur is the hip (proximal: lhipjoint, at the pelvis
// centre; distal: ltibia, the knee), ltibia the knee, lfoot the ankle
// (distal: ltoes).
struct LimbJoints {
    int proximal = -1, joint = -1, distal = -1;  // joint indices; distal -1: the joint's end site
};
std::optional<LimbJoints> limb_joints(const runtime::Skeleton& skeleton, std::string_view joint,
                                      std::string_view child = {});

// Trajectories from poses (runtime::poses).
Trajectory joint_trajectory(std::span<const runtime::Pose> poses, int joint);
Trajectory end_site_trajectory(const runtime::Skeleton& skeleton, std::span<const runtime::Pose> poses, int joint);
Limb limb_trajectories(const runtime::Skeleton& skeleton, std::span<const runtime::Pose> poses, const LimbJoints& limb);

}  // namespace hal::measures
