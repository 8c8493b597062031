#pragma once
// Wall-clock timing. The only sanctioned use of the wall clock: measuring processing time.
// Nothing in the simulation or the planner's logic may depend on it.

#include <chrono>

namespace fpas {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  void Restart() { start_ = Clock::now(); }
  double ElapsedSeconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double ElapsedMilliseconds() const { return ElapsedSeconds() * 1e3; }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace fpas
