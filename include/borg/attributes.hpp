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
// stop): out of line, but never seen as cold by the caller. GCC predicts
// every path that leads to a call of a cold function as unlikely, and it
// finds a function cold by itself when each of its paths calls one: start
// and stop do (they end in the cold start and stop of the root). With
// noinline alone GCC then took the user's function that calls exec.start()
// before its control loop and exec.stop() after it for code that rarely
// runs, and moved all of it, loop and tick call included, to .text.unlikely,
// optimized for size (a `div` for each `%`, no alignment): 20 % slower in
// borg-bench. noipa hides the entry's body from its callers, so that a call
// of exec.start() is an ordinary call (the control_loop_placement test
// checks it). Clang has no such discovery, and no noipa.
//
// BORG_INLINE: a step of condition evaluation. Behaviors with the same
// condition share its code (instantiated once), and each evaluation is
// inlined where it is asked, as hand-written `if`s would be.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define BORG_COLD [[gnu::cold, gnu::noinline]]
#if defined(__clang__)
#define BORG_ENTRY [[gnu::noinline]]
#else
#define BORG_ENTRY [[gnu::noipa]]
#endif
#define BORG_INLINE [[gnu::always_inline]] inline
#else
#define BORG_COLD
#define BORG_ENTRY
#define BORG_INLINE inline
#endif
