// keep_freed_memory (core/memory.hpp): after it, a block of a few MiB comes from the heap, not
// from its own mapping, and stays in the heap when freed — the pages a growth step faulted in are
// there for the next step. Without the call, glibc (default threshold 128 KiB) maps such a block
// and unmaps it on free, and both checks fail.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>

#include "core/memory.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

using namespace pum;

TEST_CASE("keep_freed_memory serves large blocks from the heap and keeps them when freed", "[memory]") {
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
  REQUIRE(keep_freed_memory());
  constexpr std::size_t bytes = std::size_t{8} << 20;  // above glibc's default threshold, below 32 MiB
  const struct mallinfo2 before = mallinfo2();
  char* volatile block = static_cast<char*>(std::malloc(bytes));
  REQUIRE(block != nullptr);
  std::memset(block, 1, bytes);
  const struct mallinfo2 held = mallinfo2();
  CHECK(held.hblkhd == before.hblkhd);  // no mapping of its own
  CHECK(held.arena >= bytes);
  std::free(block);
  const struct mallinfo2 after = mallinfo2();
  CHECK(after.arena == held.arena);  // the heap was not trimmed
  CHECK(after.fordblks >= bytes);    // the block's bytes are free in the heap, for the next allocation
#else
  // The sanitizers' allocator (or another libc) refuses the settings: the call says so.
  CHECK_FALSE(keep_freed_memory());
#endif
}
