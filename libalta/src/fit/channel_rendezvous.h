// The channels' side of the passes over the data (normal_equations.h):
// what a channel asks of a pass, and the rendezvous where the channels'
// requests wait for one another so that one pass serves them all.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <vector>

#include "fit/normal_equations.h"

namespace alta::fit {

// What a channel asks of a pass, and what the pass gives back.
struct NormalEquations::Request {
  bool gram = false;  // else the cost alone
  int channel = 0;
  const double* a = nullptr;
  const double* b = nullptr;
  Linearization kind = Linearization::kTrue;
  Eigen::MatrixXd* g = nullptr;
  PointCost cost;
};

// The channels' meeting point: requests wait until every channel still
// fitting has made one, and the last to arrive runs the pass for all.
// Between passes at most `threads` channels compute (their solves).
class NormalEquations::Rendezvous {
 public:
  Rendezvous(int channels, int threads) : active_(channels), threads_(threads) {}

  // Called by a channel's thread before it first computes.
  void start();
  // Adds request to the next pass and returns once it ran.
  void submit(NormalEquations& equations, Request& request);
  // Called by a channel's thread when it ends, however it ends.
  void leave(NormalEquations& equations);

 private:
  void take_turn(std::unique_lock<std::mutex>& lock);
  // With the lock held: every other channel is waiting.
  void run(NormalEquations& equations);

  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Request*> pending_;
  int active_, threads_, computing_ = 0;
  std::uint64_t round_ = 0;
  std::exception_ptr failure_;
};

}  // namespace alta::fit
