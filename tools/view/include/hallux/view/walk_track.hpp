#pragma once
// One walk as the page replays it: frames (exact logged states at about the
// page's rate) with every drawn link's pose and the overlays' numbers, and
// the plots' series at the log's full rate with the gait events.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hallux/footstep_t.hpp"
#include "hallux/model/robot_model.hpp"
#include "hallux/render/overlays.hpp"
#include "hallux/run_log/run_log.hpp"
#include "hallux/view/robot_geometry.hpp"

namespace hallux::view {

// Per-frame overlay numbers, floats at these offsets (NaN: not shown).
namespace overlay {
inline constexpr int kCom = 0;     // CoM ground projection x y
inline constexpr int kIcp = 2;     // measured ICP x y
inline constexpr int kIcpDes = 4;  // desired ICP x y (plan)
inline constexpr int kCop = 6;     // CoP of the net foot wrench = measured CMP x y
inline constexpr int kCmpDes = 8;  // desired CMP x y (plan)
// Wrenches: left foot, left toe link, right foot, right toe link; each CoP
// x y and force x y z (N, world).
inline constexpr int kWrench = 10;
inline constexpr int kWrenchStride = 5;
inline constexpr int kKnee = 30;  // left then right knee joint position x y z
inline constexpr int kFloats = 36;
}  // namespace overlay

struct GaitEvent {
  double t = 0;
  int side = 0;           // 0 left, 1 right
  std::size_t state = 0;  // index of the logged state (always also a frame)
};

struct WalkTrack {
  std::string label, log_path, model_name, urdf;
  bool has_toes = false;
  double body_weight_n = 0;  // model mass x g, the plots' BW
  render::FootOutline foot;  // for the planned footholds' outlines

  // Frames: the rate's grid (frame_selection) and every gait event's state,
  // so a jump to a heel strike shows that very state.  poses: per frame, per
  // drawn link (RobotGeometry::links order),
  // position x y z and quaternion x y z w (three.js order), world.
  std::vector<double> frame_t;  // exact log times, s
  std::vector<float> poses;
  std::vector<float> overlays;                         // overlay::kFloats per frame
  std::vector<std::int8_t> knee_state;                 // left, right per frame (joint_command_t; -1 none)
  std::vector<std::int32_t> footstep_set;              // per frame: into footstep_sets, -1 none
  std::vector<std::vector<footstep_t>> footstep_sets;  // distinct plan previews in order
  long long skipped_states = 0;                        // not finite: not drawable

  // Plots, one value per logged state.
  std::vector<double> series_t;
  std::vector<float> knee_left;                         // rad
  std::vector<float> com_z;                             // m
  std::vector<float> grf_z_bw, grf_x_bw;                // left foot (sole + toe link), BW
  std::vector<GaitEvent> heel_strikes, toe_offs;        // both feet, in time order
  std::vector<std::pair<double, double>> left_stances;  // complete: heel strike to toe-off, s
  std::string outcome;                                  // "completed", "fell at t=... s", ...
  std::size_t log_states = 0;
};

struct TrackOptions {
  double rate_hz = 100.0;       // frames per simulated second (at most)
  double contact_hold = 0.010;  // s; shorter contact changes are chatter (as in the report)
};

// `run` must hold states (ViewError otherwise); `model` is the one the states
// name, `geometry` built from it.
WalkTrack make_track(const std::string& label, const run_log::RunLog& run, const model::RobotModel& model,
                     const std::string& urdf, const RobotGeometry& geometry, const TrackOptions& options);

}  // namespace hallux::view
