// The libm functions whose glibc results depend on the CPU, defined once for every host.
//
// glibc 2.36 picks FMA/AVX2 or SSE2 variants of sin, cos, tan, atan, atan2, asin, acos, exp,
// log, pow, expm1, log2 and their float forms when the program starts (ifuncs), and its sinh,
// cosh, tanh, asinh, acosh, erf, erfc and exp10 call those variants inside. The variants differ
// in the last bit of a small share of results, which a greedy planner amplifies into another
// route (docs/determinism.md). This file defines each of them, and the few other
// common transcendental functions, as SLEEF's deterministic pure-C kernels ("cinz", no FMA, no
// table of the CPU's), so the same inputs give the same bits on every x86-64 host.
//
// It is linked as an object into every executable (CMakeLists.txt), not through a static
// library, so the linker always takes it. An executable's definition comes first in the
// dynamic symbol lookup, so OMPL, FCL, OctoMap and libstdc++ resolve to these too
// (tests/env/core/pinned_libm_test.cpp checks that lookup). Built with -fno-builtin: the compiler
// must not turn a body back into a libm call.
#include <sleef.h>

extern "C" {

#define PEACOCK_PIN_D1(name, kernel) \
  double name(double x) noexcept { return Sleef_cinz_##kernel##d1_u10purec(x); }
#define PEACOCK_PIN_F1(name, kernel) \
  float name(float x) noexcept { return Sleef_cinz_##kernel##f1_u10purec(x); }
#define PEACOCK_PIN_BOTH(kernel) \
  PEACOCK_PIN_D1(kernel, kernel) \
  PEACOCK_PIN_F1(kernel##f, kernel)

PEACOCK_PIN_BOTH(sin)
PEACOCK_PIN_BOTH(cos)
PEACOCK_PIN_BOTH(tan)
PEACOCK_PIN_BOTH(asin)
PEACOCK_PIN_BOTH(acos)
PEACOCK_PIN_BOTH(atan)
PEACOCK_PIN_BOTH(exp)
PEACOCK_PIN_BOTH(exp2)
PEACOCK_PIN_BOTH(exp10)
PEACOCK_PIN_BOTH(expm1)
PEACOCK_PIN_BOTH(log)
PEACOCK_PIN_BOTH(log2)
PEACOCK_PIN_BOTH(log10)
PEACOCK_PIN_BOTH(log1p)
PEACOCK_PIN_BOTH(sinh)
PEACOCK_PIN_BOTH(cosh)
PEACOCK_PIN_BOTH(tanh)
PEACOCK_PIN_BOTH(asinh)
PEACOCK_PIN_BOTH(acosh)
PEACOCK_PIN_BOTH(erf)

double erfc(double x) noexcept { return Sleef_cinz_erfcd1_u15purec(x); }
float erfcf(float x) noexcept { return Sleef_cinz_erfcf1_u15purec(x); }

double atan2(double y, double x) noexcept { return Sleef_cinz_atan2d1_u10purec(y, x); }
float atan2f(float y, float x) noexcept { return Sleef_cinz_atan2f1_u10purec(y, x); }
double pow(double x, double y) noexcept { return Sleef_cinz_powd1_u10purec(x, y); }
float powf(float x, float y) noexcept { return Sleef_cinz_powf1_u10purec(x, y); }

// GCC turns a sin and a cos of one argument into one sincos call.
void sincos(double x, double* s, double* c) noexcept {
  const Sleef_double_2 r = Sleef_cinz_sincosd1_u10purec(x);
  *s = r.x;
  *c = r.y;
}
void sincosf(float x, float* s, float* c) noexcept {
  const Sleef_float_2 r = Sleef_cinz_sincosf1_u10purec(x);
  *s = r.x;
  *c = r.y;
}

#undef PEACOCK_PIN_BOTH
#undef PEACOCK_PIN_F1
#undef PEACOCK_PIN_D1

}  // extern "C"
