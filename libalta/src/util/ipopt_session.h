// One Ipopt solve's application, as every Ipopt user in libalta
// (fit/ipopt_fitter.cpp, rational/qp_ipopt.cpp) needs it: quiet (no
// banner, no output), reading no ipopt.opt from the working directory,
// and holding the process-wide Ipopt lock for as long as it exists.
//
// The lock: Debian 12's Ipopt 3.11.9 solves its linear systems with MUMPS,
// which is not thread-safe (two threads solving at once crash in it within
// a few hundred solves: "PB allocation in DMUMPS_LOAD_INIT", then a
// segmentation fault); Ipopt serializes its calls into MUMPS itself only
// since 3.14.0. It is taken before the application is created and released
// after the application (and with it MUMPS) is gone.
#pragma once

#include <IpIpoptApplication.hpp>
#include <mutex>
#include <sstream>

namespace alta::util {

class IpoptSession {
 public:
  IpoptSession() : lock_(mutex()), app_(IpoptApplicationFactory()) {
    app_->Options()->SetIntegerValue("print_level", 0);
    app_->Options()->SetStringValue("sb", "yes");
  }
  IpoptSession(const IpoptSession&) = delete;
  IpoptSession& operator=(const IpoptSession&) = delete;

  Ipopt::SmartPtr<Ipopt::OptionsList> options() { return app_->Options(); }
  // After the options are set; false when Ipopt refuses them.
  bool initialize() {
    std::istringstream no_options_file;
    return app_->Initialize(no_options_file) == Ipopt::Solve_Succeeded;
  }
  Ipopt::IpoptApplication& app() { return *app_; }

 private:
  // An inline function's static is one object in the whole program.
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  // Declared first, destroyed last.
  std::lock_guard<std::mutex> lock_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
};

}  // namespace alta::util
