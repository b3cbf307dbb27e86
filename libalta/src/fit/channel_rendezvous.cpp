#include "fit/channel_rendezvous.h"

#include <algorithm>
#include <thread>
#include <utility>

namespace alta::fit {

void NormalEquations::Rendezvous::start() {
  std::unique_lock lock(mutex_);
  take_turn(lock);
}

void NormalEquations::Rendezvous::submit(NormalEquations& equations, Request& request) {
  std::unique_lock lock(mutex_);
  pending_.push_back(&request);
  --computing_;
  if (static_cast<int>(pending_.size()) == active_) {
    run(equations);
  } else {
    cv_.notify_all();  // a turn to compute is free
    const std::uint64_t round = round_;
    cv_.wait(lock, [&] { return round_ != round; });
  }
  take_turn(lock);  // leave() gives it back, however the channel ends
  if (failure_) std::rethrow_exception(failure_);
}

void NormalEquations::Rendezvous::leave(NormalEquations& equations) {
  std::unique_lock lock(mutex_);
  --active_;
  --computing_;
  if (!pending_.empty() && static_cast<int>(pending_.size()) == active_)
    run(equations);
  else
    cv_.notify_all();
}

void NormalEquations::Rendezvous::take_turn(std::unique_lock<std::mutex>& lock) {
  cv_.wait(lock, [&] { return computing_ < threads_; });
  ++computing_;
}

void NormalEquations::Rendezvous::run(NormalEquations& equations) {
  std::vector<Request*> batch;
  std::swap(batch, pending_);
  std::sort(batch.begin(), batch.end(),
            [](const Request* x, const Request* y) { return x->channel < y->channel; });
  try {
    equations.pass(batch);
  } catch (...) {
    failure_ = std::current_exception();
  }
  ++round_;
  cv_.notify_all();
}

void NormalEquations::for_each_channel(int channels, const std::function<void(int)>& fit) {
  if (channels <= 1) {
    for (int c = 0; c < channels; ++c) fit(c);
    return;
  }
  rendezvous_ = std::make_unique<Rendezvous>(channels, threads_);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(channels));
  {
    std::vector<std::jthread> pool;
    for (int c = 0; c < channels; ++c)
      pool.emplace_back([&, c] {
        rendezvous_->start();
        try {
          fit(c);
        } catch (...) {
          errors[static_cast<std::size_t>(c)] = std::current_exception();
        }
        rendezvous_->leave(*this);
      });
  }
  rendezvous_.reset();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

void NormalEquations::submit(Request& request) {
  if (rendezvous_)
    rendezvous_->submit(*this, request);
  else
    pass({&request});
}

}  // namespace alta::fit
