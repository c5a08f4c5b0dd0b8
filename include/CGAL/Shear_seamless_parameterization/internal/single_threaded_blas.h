// Copyright (c) 2026 The Shear_seamless_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Shear_seamless_parameterization team

#ifndef CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_SINGLE_THREADED_BLAS_H
#define CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_SINGLE_THREADED_BLAS_H

// Why: CHOLMOD 5 (Debian's SuiteSparse 5.12) wraps small loops of its supernodal factorization
// (clearing a supernode, scattering a column) in OpenMP regions whose team size is compiled in
// (`num_threads(CHOLMOD_OMP_NUM_THREADS)`, 4, whatever the machine), and OpenBLAS threads every
// dense kernel. On a 2-core machine the threads spend their time waking each other (horse.ply,
// 97k faces: 2.6 million futex calls, 13.6 s of system time in a 22.3 s run; with both serial
// 16.7 s, the layout 11.7 -> 8.6 s and Newton 8.2 -> 6.2 s). The supernodes of a surface mesh's
// Hessian are small (separators of a few hundred columns), too small to gain from threads.
//
// The scope below makes the calls inside it single-threaded and restores the caller's settings
// after: OpenMP's max-active-levels set to 0 (every parallel region runs on one thread; the
// num_threads clause cannot override it) and, for OpenBLAS's pthreads build, its thread count
// set to 1 (its OpenMP build is serialized by the first; its openblas_set_num_threads would
// change the caller's omp_set_num_threads and reallocate its buffers). Both libraries
// are reached through the symbols the process already has loaded (CHOLMOD depends on libgomp
// and on the BLAS), looked up at run time, so nothing is linked for it and a program without
// them (another BLAS, no OpenMP) is left as it is.

#if (defined(__unix__) || defined(__APPLE__)) && __has_include(<dlfcn.h>)
#include <dlfcn.h>
#define CGAL_SSP_INTERNAL_HAS_DLSYM 1
#endif

namespace CGAL {
namespace Shear_seamless_parameterization {
namespace internal {

// The thread controls of OpenMP and OpenBLAS found in the process (null when absent).
struct Thread_controls
{
  typedef void (*Set_int)(int);
  typedef int (*Get_int)();
  Set_int omp_set_max_active_levels = nullptr;
  Get_int omp_get_max_active_levels = nullptr;
  Set_int openblas_set_num_threads = nullptr;
  Get_int openblas_get_num_threads = nullptr;
  Get_int openblas_get_parallel = nullptr;  // 0 sequential, 1 pthreads, 2 OpenMP

  static const Thread_controls& instance()
  {
    static const Thread_controls controls;  // looked up once (thread-safe static)
    return controls;
  }
  bool has_openmp() const { return omp_set_max_active_levels != nullptr && omp_get_max_active_levels != nullptr; }
  /// OpenBLAS with its own (pthreads) threads, whose count is set here
  bool has_openblas() const
  {
    return openblas_set_num_threads != nullptr && openblas_get_num_threads != nullptr &&
           openblas_get_parallel != nullptr && openblas_get_parallel() == 1;
  }

private:
  Thread_controls()
  {
#if defined(CGAL_SSP_INTERNAL_HAS_DLSYM)
    omp_set_max_active_levels = reinterpret_cast<Set_int>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
    omp_get_max_active_levels = reinterpret_cast<Get_int>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
    openblas_set_num_threads = reinterpret_cast<Set_int>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    openblas_get_num_threads = reinterpret_cast<Get_int>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    openblas_get_parallel = reinterpret_cast<Get_int>(dlsym(RTLD_DEFAULT, "openblas_get_parallel"));
#endif
  }
};

// The number of threads OpenBLAS would use now (0 when OpenBLAS, pthreads build, is not in the
// process).
inline int openblas_threads()
{
  const Thread_controls& c = Thread_controls::instance();
  return c.has_openblas() ? c.openblas_get_num_threads() : 0;
}

// OpenMP's max-active-levels now (-1 when OpenMP is not in the process).
inline int openmp_max_active_levels()
{
  const Thread_controls& c = Thread_controls::instance();
  return c.has_openmp() ? c.omp_get_max_active_levels() : -1;
}

// While it lives (when `active`), OpenMP parallel regions and OpenBLAS kernels run on the
// calling thread only; the caller's settings come back at its end. Not for concurrent use from
// several threads: OpenBLAS's count is process-wide (two threads factorizing at once may see
// each other's setting), and libgomp before GCC 11 keeps max-active-levels process-wide too.
class Single_threaded_blas_scope
{
public:
  explicit Single_threaded_blas_scope(bool active = true)
  {
    if(!active) return;
    const Thread_controls& c = Thread_controls::instance();
    if(c.has_openmp())
    {
      m_levels = c.omp_get_max_active_levels();
      if(m_levels != 0) c.omp_set_max_active_levels(0);
    }
    if(c.has_openblas())
    {
      m_blas_threads = c.openblas_get_num_threads();
      if(m_blas_threads > 1) c.openblas_set_num_threads(1);
    }
  }
  ~Single_threaded_blas_scope()
  {
    const Thread_controls& c = Thread_controls::instance();
    if(m_levels > 0) c.omp_set_max_active_levels(m_levels);
    if(m_blas_threads > 1) c.openblas_set_num_threads(m_blas_threads);
  }
  Single_threaded_blas_scope(const Single_threaded_blas_scope&) = delete;
  Single_threaded_blas_scope& operator=(const Single_threaded_blas_scope&) = delete;

private:
  int m_levels = -1;
  int m_blas_threads = 0;
};

} // namespace internal
} // namespace Shear_seamless_parameterization
} // namespace CGAL

#undef CGAL_SSP_INTERNAL_HAS_DLSYM

#endif // CGAL_SHEAR_SEAMLESS_PARAMETERIZATION_INTERNAL_SINGLE_THREADED_BLAS_H
