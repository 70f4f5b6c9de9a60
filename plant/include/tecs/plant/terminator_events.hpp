#pragma once
// Terminator crossings of one point (the system's centre of mass): entering and leaving the
// penumbra and the umbra, each with its time. The watch samples the shadow margins
// (earth_shadow.hpp) once per control tick and places a crossing where the margin, linear
// between the two samples, is zero: the margins are smooth, so over a 0.1 s tick (760 m of
// orbit) the interpolation error is ~1e-6 s, far below the ~8 s a penumbra lasts at 450 km.
// Sampled further apart (`tecs sim` stepping across ticks), each crossing is then located on
// the margins between the samples (regula falsi). The cylindrical shadow has no penumbra: only the umbra's crossings are reported.
//
// On the sunward side of the terminator plane (r.s >= 0) both shadows are out of reach (the
// penumbra's cone reaches 70 m above the ground there at most), so the plant samples the
// margins only behind it and tells the watch "sunward" otherwise (advance_sunward): at 450 km
// the shadow begins 21 deg of orbit past that plane, so no crossing lies between a sunward
// sample and the next.

#include <functional>
#include <string_view>
#include <vector>

#include "tecs/plant/earth_shadow.hpp"

namespace tecs::plant {

enum class TerminatorCrossing { enter_penumbra, enter_umbra, leave_umbra, leave_penumbra };

std::string_view to_string(TerminatorCrossing crossing);

struct TerminatorEvent {
  double time_s = 0.0;  //!< sim time of the crossing [s]
  TerminatorCrossing crossing = TerminatorCrossing::enter_penumbra;
};

class TerminatorWatch {
 public:
  explicit TerminatorWatch(ShadowModel model) : model_(model) {}

  //! (Re)starts the watch from a sample, forgetting nothing already recorded.
  void start(double t_s, const ShadowMargins& margins);
  //! Records the crossings between the previous sample and this one, oldest first.
  void advance(double t_s, const ShadowMargins& margins);
  //! The same, each crossing then located where its margin is zero by `margins_at` (the
  //! margins anywhere between the two samples, e.g. from an integrator's dense output), to
  //! 1e-6 s: for samples far apart (an integrator stepping across ticks).
  void advance(double t_s, const ShadowMargins& margins, const std::function<ShadowMargins(double)>& margins_at);
  //! A sample on the sunward side of the terminator plane: lit, margins not computed.
  void advance_sunward(double t_s);

  const std::vector<TerminatorEvent>& events() const { return events_; }

 private:
  ShadowModel model_;
  bool started_ = false;
  bool sunward_ = false;  //!< the previous sample was sunward: margins_ unknown, and positive
  double t_s_ = 0.0;
  ShadowMargins margins_;
  std::vector<TerminatorEvent> events_;
};

}  // namespace tecs::plant
