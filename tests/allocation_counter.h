#pragma once
// Counts heap allocations in a test binary. Include it in exactly one source file of a test
// executable; AllocationCount() is the number of allocations so far (all threads).
//
// Every heap allocation reaches the C allocator: libstdc++'s operator new (all forms) calls
// malloc or aligned_alloc, Eigen calls malloc, C code calls calloc/realloc/posix_memalign. So the
// C functions are what is counted:
//   - normal builds: malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign and valloc
//     are defined here, interposing glibc's, counting and forwarding to glibc's own __libc_*;
//   - AddressSanitizer builds (ASan owns malloc and cannot be interposed): ASan's allocator hook
//     (__sanitizer_install_malloc_and_free_hooks) counts every allocation it serves.
// ExpectCounterSeesEveryAllocator() is the positive control each allocation test runs: one
// allocation through each of those functions, operator new, new[], aligned new and an Eigen
// dynamic matrix must each move the count.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define BRAVER_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BRAVER_TEST_ASAN 1
#endif
#endif

namespace braver::test {
// Constant-initialized (no guard, usable before main and from inside malloc).
inline std::atomic<long> g_allocations{0};
inline long AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }
inline void CountAllocation() { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace braver::test

#ifdef BRAVER_TEST_ASAN
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace braver::test {
inline void AsanMallocHook(const volatile void*, std::size_t) { CountAllocation(); }
inline void AsanFreeHook(const volatile void*) {}
inline const int kAsanHooksInstalled = __sanitizer_install_malloc_and_free_hooks(AsanMallocHook, AsanFreeHook);
}  // namespace braver::test
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);

void* malloc(std::size_t size) noexcept {
  braver::test::CountAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  braver::test::CountAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) noexcept {
  braver::test::CountAllocation();
  return __libc_realloc(ptr, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  braver::test::CountAllocation();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  braver::test::CountAllocation();
  return __libc_memalign(alignment, size);
}
void* valloc(std::size_t size) noexcept {
  braver::test::CountAllocation();
  return __libc_valloc(size);
}
int posix_memalign(void** ptr, std::size_t alignment, std::size_t size) noexcept {
  braver::test::CountAllocation();
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  *ptr = __libc_memalign(alignment, size);
  return *ptr != nullptr ? 0 : ENOMEM;
}
}  // extern "C"
#endif

namespace braver::test {

// The positive control: each way of allocating moves the count by at least one. (The pointers go
// through a volatile so that the compiler cannot elide the allocate/free pairs.)
inline void ExpectCounterSeesEveryAllocator() {
  static void* volatile sink;
  const auto moved = [](const char* what, auto allocate_and_free) {
    const long before = AllocationCount();
    allocate_and_free();
    EXPECT_GE(AllocationCount() - before, 1) << "the allocation counter misses " << what;
  };
  moved("malloc", [] { sink = std::malloc(24); std::free(sink); });
  moved("calloc", [] { sink = std::calloc(3, 8); std::free(sink); });
  moved("realloc", [] { sink = std::realloc(nullptr, 40); std::free(sink); });
  moved("aligned_alloc", [] { sink = std::aligned_alloc(64, 128); std::free(sink); });
  moved("posix_memalign", [] {
    void* p = nullptr;
    if (posix_memalign(&p, 64, 96) == 0) sink = p;
    std::free(p);
  });
  moved("operator new", [] { int* p = new int(3); sink = p; delete p; });
  moved("operator new[]", [] { double* p = new double[7]; sink = p; delete[] p; });
  moved("aligned operator new", [] {
    struct alignas(64) Wide { double x[8]; };
    Wide* p = new Wide;
    sink = p;
    delete p;
  });
  moved("Eigen::MatrixXd", [] {
    Eigen::MatrixXd m(9, 9);
    sink = m.data();
  });
}

}  // namespace braver::test
