// borg/attributes.hpp - where the tick's code goes.
//
// BORG_COLD: a function off the tick's hot path. Starting, stopping,
// failing and learning happen a few times per run; the tick happens every
// cycle. The rare paths stay out of line: each is compiled once per behavior
// (or once per selector type) instead of being copied into every parent's
// tick, which keeps the tick short, the binary small and the compile time
// linear in the graph's size.
//
// BORG_ENTRY: a rare entry point the user calls (the executive's start and
// stop): out of line, but not cold. GCC predicts every path that leads to a
// call of a cold function as unlikely, so a cold exec.stop() after the
// user's control loop would mark the whole loop, tick included, as cold
// code (optimized for size, left unaligned).
//
// BORG_INLINE: a step of condition evaluation. Behaviors with the same
// condition share its code (instantiated once), and each evaluation is
// inlined where it is asked, as hand-written `if`s would be.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define BORG_COLD [[gnu::cold, gnu::noinline]]
#define BORG_ENTRY [[gnu::noinline]]
#define BORG_INLINE [[gnu::always_inline]] inline
#else
#define BORG_COLD
#define BORG_ENTRY
#define BORG_INLINE inline
#endif
