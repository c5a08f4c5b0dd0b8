// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_REUSE_FREED_MEMORY_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_REUSE_FREED_MEMORY_H

#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <cstdlib>  // (also defines __GLIBC__ on glibc, through <features.h>)

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace CGAL {
namespace Shear_seamless_parameterization {

/// \ingroup PkgShearSeamlessParameterizationHelpers
/// Sets the process's memory allocator (glibc's `malloc`) to keep the memory the pipeline
/// frees and reuse it, instead of handing it back to the system and faulting fresh pages in at
/// the next allocation. It changes the whole process, so the library never calls it: the
/// package's programs do, first thing in `main()`; a program of yours may.
///
/// Why: every Newton iteration, stiffening round and quantization allocates and frees
/// Hessians, their reductions and factorization workspaces of many megabytes. With glibc's
/// defaults a freed block above a dynamic threshold (128 KiB to 32 MiB) goes back to the
/// system, and its next use faults every 4 KiB page in again, the kernel zeroing each; on the
/// 2-core virtual machine of the benchmarks that was a fifth to a third of the run (`perf`:
/// 125k page faults on horse.ply before Newton, 0.2 s of beetle.off's first Poisson solve).
/// Set here: blocks below 32 MiB (glibc's largest `M_MMAP_THRESHOLD`) come from the heap; the
/// heap is trimmed only when 1 GiB is free at its top (`M_TRIM_THRESHOLD`); it grows by 1 GiB
/// of address space at a time (`M_TOP_PAD`; pages count when touched), and the first such
/// growth, done here, is advised to the kernel as transparent huge pages (`madvise(...,
/// MADV_HUGEPAGE)`, 2 MiB a fault; a kernel that does not allow them ignores the advice).
/// Call it first in `main()`, before threads and large allocations: only the main heap gets
/// the huge pages (not the arenas of other threads, nor blocks of 32 MiB and more). Every
/// growth of the heap asks for 1 GiB more address space than it needs: under a tight
/// `RLIMIT_AS` or strict overcommit accounting, leave it out. On 64-bit glibc only.
/// Measured (`ssp_parameterize`, iso + 10 shear, identical output, median of 3-5 runs): horse.ply
/// (97k faces) 11.2 -> 9.1 s, beetle.off (39k) 2.80 -> 2.09 s, camelhead.off (23k) 1.78 ->
/// 1.58 s; the settings without the huge pages gave 1.06x, 1.17x and 1.11x. The peak resident
/// memory is about the same (horse 399 -> 409 MB); a long-running process keeps what it
/// freed (up to 1 GiB) for its next allocations.
///
/// \return whether the three allocator settings were taken (false on a C library other than
/// glibc, where nothing is changed)
inline bool reuse_freed_memory()
{
#if defined(__GLIBC__)
  if(sizeof(void*) < 8) return false;  // (32-bit: a 32 MiB threshold is refused, 1 GiB pads are too much)
  const std::size_t mib = std::size_t(1024) * 1024;
  if(mallopt(M_MMAP_THRESHOLD, int(32 * mib)) != 1) return false;
  const bool trim_threshold = mallopt(M_TRIM_THRESHOLD, int(1024 * mib)) == 1;
  const bool top_pad = mallopt(M_TOP_PAD, int(1024 * mib)) == 1;
  // Grow the heap now (by the pad) and ask for transparent huge pages in what it grew by. The
  // probe is larger than the free memory the heap holds, so that it cannot be served from it.
  std::size_t probe = mib;
#if __GLIBC__ > 2 || __GLIBC_MINOR__ >= 33
  probe = (std::max)(probe, mallinfo2().fordblks + mib);
#endif
  if(probe < 31 * mib)
  {
    char* const old_top = static_cast<char*>(sbrk(0));
    void* volatile block = std::malloc(probe);  // volatile: not elided with its free()
    char* const new_top = static_cast<char*>(sbrk(0));
    const std::uintptr_t huge = 2 * mib;
    const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(old_top) + huge - 1) & ~(huge - 1);
    const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(new_top) & ~(huge - 1);
    if(old_top != reinterpret_cast<char*>(-1) && new_top != reinterpret_cast<char*>(-1) && end > begin)
      madvise(reinterpret_cast<void*>(begin), std::size_t(end - begin), MADV_HUGEPAGE);  // advice: failure is harmless
    std::free(block);
  }
  return trim_threshold && top_pad;
#else
  return false;
#endif
}

} // namespace Shear_seamless_parameterization
} // namespace CGAL

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_REUSE_FREED_MEMORY_H
