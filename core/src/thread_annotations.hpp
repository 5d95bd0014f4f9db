#pragma once
// oneTBB runs a parallel_for's tasks after it starts them and returns after they end, but that
// ordering lives in libtbb.so, which is not built with ThreadSanitizer: under TSan, the engine
// states it where its parallel work starts and ends, so that a real race is not lost among false
// ones (tools/ci/tsan.supp covers the task objects inside TBB's headers). No cost otherwise.
#if defined(__SANITIZE_THREAD__)
#define TUNER_ANNOTATE_THREADS 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define TUNER_ANNOTATE_THREADS 1
#endif
#endif

#ifdef TUNER_ANNOTATE_THREADS
#include <sanitizer/tsan_interface.h>
#endif

namespace tuner::detail {

// Everything one thread did before happens_before(p) is visible to another after
// happens_after(p).
inline void happens_before([[maybe_unused]] const void* p) {
#ifdef TUNER_ANNOTATE_THREADS
  __tsan_release(const_cast<void*>(p));
#endif
}

inline void happens_after([[maybe_unused]] const void* p) {
#ifdef TUNER_ANNOTATE_THREADS
  __tsan_acquire(const_cast<void*>(p));
#endif
}

}  // namespace tuner::detail
