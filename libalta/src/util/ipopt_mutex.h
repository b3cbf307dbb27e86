// The one lock of every Ipopt solve in libalta (fit/ipopt_fitter.cpp,
// rational/qp_ipopt.cpp). Debian 12's Ipopt 3.11.9 solves its linear
// systems with MUMPS, which is not thread-safe; Ipopt serializes its calls
// into MUMPS itself only since 3.14.0. Hold it from the creation of an
// IpoptApplication to its destruction.
#pragma once

#include <mutex>

namespace alta::util {

// An inline function's static is one object in the whole program.
inline std::mutex& ipopt_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace alta::util
