// Memory the caller is about to fill, faulted in at once: the rows of a run are reserved in
// one block (RunLoop::start, which faults in at most its first 16 MiB), and each 4 KiB page
// of it would otherwise cost a page fault when its first row is written (300 of them for an
// hour at 1 s rows, a millisecond on the 2-core VM this was measured on). One
// madvise(MADV_POPULATE_WRITE) call (Linux 5.14) maps the whole block instead; elsewhere, or when
// the kernel refuses, nothing happens and the pages fault as before.
#pragma once

#include <cstddef>

namespace shipmotion {

void prefaultForWriting(void* begin, std::size_t bytes);

}  // namespace shipmotion
