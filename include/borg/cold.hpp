// borg/cold.hpp - BORG_COLD: a function off the tick's hot path.
//
// Starting, stopping, failing and learning happen a few times per run; the
// tick happens every cycle. Marking the rare paths cold keeps them out of
// line: each is compiled once per behavior (or once per selector type)
// instead of being copied into every parent's tick, which keeps the tick
// short, the binary small and the compile time linear in the graph's size.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define BORG_COLD [[gnu::cold, gnu::noinline]]
#else
#define BORG_COLD
#endif
