#pragma once
// Training a stream allocates and frees tens of MB of matrices (the Grams of
// the fits, their temporaries). glibc hands large freed blocks back to the
// kernel, so the next training takes fresh pages, which the kernel zero-fills
// one page fault at a time: on the build VM that was a fifth of the start-up
// (docs/PERFORMANCE.md, "Start-up without fresh pages"). This keeps freed
// blocks below 32 MB in the process for reuse. It is process-wide, so only
// programs that own their process call it (the tools); elsewhere than glibc
// it does nothing.

namespace face {

// Call once, early (before threads start). Returns false where it had no effect.
bool keep_freed_training_memory();

}  // namespace face
