// The fixed-size storage Model::evaluate works in: up to
// kMaxComponentParameters parameters of one component and up to
// kMaxCachedShapes shapes reused across channels, with no allocation and no
// construction of slots that are never assigned.
#pragma once

#include <cstddef>
#include <new>

namespace alta::model {

inline constexpr int kMaxComponentParameters = 16;
inline constexpr std::size_t kMaxCachedShapes = 8;

namespace detail {
// Storage for up to N values of T, constructed only when assigned: a Jet
// zeroes its derivatives when default-constructed, and the model's inner
// loop would otherwise spend most of its time zeroing slots it never reads.
template <class T, std::size_t N>
struct Slots {
  union {
    T v[N];
  };
  Slots() {}
  ~Slots() {}
  void set(std::size_t i, const T& value) { new (&v[i]) T(value); }
  T* data() { return v; }
  const T& operator[](std::size_t i) const { return v[i]; }
};
}  // namespace detail

}  // namespace alta::model
