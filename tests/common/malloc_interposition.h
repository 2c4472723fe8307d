#pragma once
// Whether an allocation-count test may interpose malloc: only on glibc and not under a
// sanitizer, which owns malloc (interposing it as well breaks its runtime). gcc says so with
// __SANITIZE_ADDRESS__ / __SANITIZE_THREAD__, clang 14 only through __has_feature. Defines
// TACSIM_COUNT_MALLOC when the test may count malloc-family calls.

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define TACSIM_SANITIZED_MALLOC 1
#endif
#endif
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__) && \
    !defined(TACSIM_SANITIZED_MALLOC)
#define TACSIM_COUNT_MALLOC 1
#endif
