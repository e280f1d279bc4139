#pragma once
// GTS_ALWAYS_INLINE: forces inlining of the small templated pieces of the dynamics path
// (deadzone (3), the law (15)–(17),(21), the plant (14), the closed-loop right-hand side) into
// the integrators' stage loops, for double and ceres::Jet alike. Without it GCC keeps the FL
// law out of line (a third of the simulation kernel's samples) and spills registers around
// its libm calls. Inlining changes no floating-point operation: results are bit-identical.
//
// GTS_FLATTEN: inlines every call inside one function, recursively (libm aside): the RK4 steps
// on ceres::Jet, where GCC otherwise leaves the Jets' unrolled Eigen assignments and small
// helpers as calls. Same operations, bit-identical results.
#if defined(__GNUC__) || defined(__clang__)
#define GTS_ALWAYS_INLINE inline __attribute__((always_inline))
#define GTS_FLATTEN __attribute__((flatten))
#else
#define GTS_ALWAYS_INLINE inline
#define GTS_FLATTEN
#endif
