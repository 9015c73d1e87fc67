#include <chrono>

#include "flexflight/master/error.hpp"
#include "flexflight/master/run.hpp"

namespace flexflight::master {

SimulationResult simulate(System& system, CouplingAlgorithm& algorithm, const std::vector<StartValue>& starts,
                          const SimulationSettings& s, CsvWriter& csv) {
  SimulationResult r;
  const auto wall0 = std::chrono::steady_clock::now();
  auto finish = [&] {
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
  };
  if (s.step <= 0) throw Error("step size must be > 0");
  if (s.stop <= s.start) throw Error("stop time must be greater than start time");
  if (s.outputInterval < 0) throw Error("output interval must be >= 0");
  r.tEnd = s.start;
  try {
    system.initialize(starts, s.start, s.stop);
    csv.writeRow(system, s.start);
    Ticks t = s.start;
    for (std::uint64_t n = 1; t < s.stop; ++n) {
      // t_n from the step count (not accumulated), so instants are exact multiples of h.
      const Ticks next = std::min<Ticks>(s.start + static_cast<Ticks>(n) * s.step, s.stop);
      algorithm.step(system, t, next - t);
      t = next;
      r.steps = n;
      r.tEnd = t;
      const bool outputInstant = s.outputInterval == 0 || (t - s.start) % s.outputInterval == 0;
      if (outputInstant || t == s.stop) csv.writeRow(system, t);
    }
    system.terminate();
  } catch (const Error& e) {
    r.ok = false;
    r.error = e.what();
  }
  return finish();
}

}  // namespace flexflight::master
