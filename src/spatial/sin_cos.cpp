#include "eom/spatial/sin_cos.hpp"

#include <cmath>

#if defined(__SSE2__)
#include <sleef.h>
#endif

namespace eom {

void sin_cos_in_place(double* s, double* c, int n) {
  int k = 0;
#if defined(__SSE2__)
  // one pair: a vector call's latency exceeds two scalar calls' (the double
  // pendulum's D took 107 ns through SLEEF, 101 through libm); from two pairs
  // on, SLEEF's throughput wins (solo12's D: 860 -> 760 ns)
  if (n > 2) {
    // Sleef_sincosd2_u10 picks SSE2, SSE4 or AVX2 (with FMA) code at run time
    for (; k + 1 < n; k += 2) {
      const Sleef___m128d_2 r = Sleef_sincosd2_u10(_mm_loadu_pd(s + k));
      _mm_storeu_pd(s + k, r.x);
      _mm_storeu_pd(c + k, r.y);
    }
  }
#endif
  for (; k < n; ++k) {
    const double x = s[k];  // one sincos call (the compiler fuses sin and cos of one x)
    c[k] = std::cos(x);
    s[k] = std::sin(x);
  }
}

}  // namespace eom
