// inline.h — DEMV_INLINE: a function the contact loop always inlines.
//
// Each stepper instantiation (model/engine/stepper.h) holds the whole loop over
// contacts, and a translation unit holds 16 of them per tangential model; GCC's
// inliner then stops at its unit-growth limits and leaves small kernel helpers
// (the frame, the relative velocity, the tangential model's evaluation) as calls
// inside the loop. Marked helpers are inlined wherever they are used: the
// arithmetic is the same, only the calls go. Raising the limits for the whole
// unit (--param inline-unit-growth) did as well but tripled its compile time.
//
// DEMV_NO_FORCED_INLINE (the sanitizer build, scripts/sanitize.sh) leaves both to the compiler: at -O0
// a flattened stage of the lane loop, ASan-instrumented, took minutes and gigabytes per unit.
#pragma once

#ifdef DEMV_NO_FORCED_INLINE
#define DEMV_INLINE inline
#define DEMV_FLATTEN
#else
#define DEMV_INLINE [[gnu::always_inline]] inline

// DEMV_FLATTEN: a function of the contact loop into which everything it calls is inlined (the lane
// registers stay in registers across the helpers, their generators and the laws).
#define DEMV_FLATTEN [[gnu::flatten]]
#endif
