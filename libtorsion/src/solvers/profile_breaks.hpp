// Integrating across the kinks and jumps of torque profiles (Network::time_torques): the
// steppers stop at each and start afresh, so no step straddles one (error control would shrink
// the step towards zero at a jump from a state at rest).
#pragma once

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <vector>

#include "torsion/network.hpp"

namespace torsion::internal {

// The rows of every profile inside (0, end_s), sorted, each once.
inline std::vector<double> ProfileBreaks(const Network& net, double end_s) {
  std::vector<double> breaks;
  for (const auto& t : net.time_torques)
    for (double time : t.profile.time_s)
      if (time > 0 && time < end_s) breaks.push_back(time);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  return breaks;
}

// odeint's integrate_times over increasing `times`, restarted at every break: observe(x, t) at
// each of `times`, never at a break that is not one of them.
template <typename System, typename State, typename Observer>
void IntegrateTimesAcrossBreaks(const System& system, State& x, const std::vector<double>& times,
                                const std::vector<double>& breaks, double tolerance,
                                Observer observe) {
  namespace odeint = boost::numeric::odeint;
  std::size_t next = 0;
  double t = times.empty() ? 0.0 : times.front();
  auto stop_at = breaks.begin();
  while (next < times.size()) {
    while (stop_at != breaks.end() && *stop_at <= t) ++stop_at;
    const double end = stop_at == breaks.end() ? times.back() : std::min(*stop_at, times.back());
    // This segment's times: its start (observed only if it is one of `times`), the samples in
    // (t, end], and its end.
    std::vector<double> segment = {t};
    std::vector<bool> observed = {next < times.size() && times[next] == t};
    if (observed[0]) ++next;
    while (next < times.size() && times[next] <= end) {
      segment.push_back(times[next++]);
      observed.push_back(true);
    }
    if (segment.back() < end) segment.push_back(end), observed.push_back(false);
    std::size_t k = 0;
    if (segment.size() == 1) {
      if (observed[0]) observe(x, t);
    } else {
      // A controlled stepper lands on every time, so none of its steps passes the segment's
      // end (a dense-output stepper steps beyond it and interpolates back).
      odeint::integrate_times(
          odeint::make_controlled(tolerance * 1e-6, tolerance, odeint::runge_kutta_dopri5<State>()),
          system, x, segment.begin(), segment.end(), (segment[1] - segment[0]) * 0.1,
          [&](const State& s, double time) {
            if (observed[k++]) observe(s, time);
          });
    }
    t = end;
    if (end >= times.back()) break;
  }
}

}  // namespace torsion::internal
