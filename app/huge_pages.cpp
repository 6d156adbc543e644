// The program's operator new: blocks of 2 MiB and more on transparent huge pages.
//
// A render's large arrays (a model's text and its vertices, the map's texels, the image) are
// written once, front to back, soon after they are allocated. With 4 KiB pages every one of those
// pages costs a page fault on first touch; on a virtual machine a fault costs microseconds, and
// on this project's machines they were the largest single cost of loading a big model (the
// dragon's 33 MB of OBJ: 0.70 s to load with 4 KiB pages, 0.33 s with huge pages; bench/README.md).
// Debian's kernel leaves transparent huge pages to madvise(2) ("[madvise]" in
// /sys/kernel/mm/transparent_hugepage/enabled), and glibc asks for them only when told to by
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1, which a program cannot set for itself once started. So
// the program asks: a large block is allocated aligned to 2 MiB and its whole 2 MiB pages marked
// MADV_HUGEPAGE. Small blocks, and everything freed, go through malloc and free as before (the
// aligned and nothrow forms of the standard library already do, so only these two are replaced).
//
// This is the program's choice, not the library's: libglance never replaces operator new. Under
// AddressSanitizer the sanitizer's own operator new stays, with its new/delete checks.
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define GLANCE_KEEP_OPERATOR_NEW 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLANCE_KEEP_OPERATOR_NEW 1
#endif
#endif

#if !defined(GLANCE_KEEP_OPERATOR_NEW) && defined(__linux__)
#include <sys/mman.h>

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;

void* allocate(std::size_t n) {
    if (n >= kHugePage) {
        const std::size_t rounded = (n + kHugePage - 1) & ~(kHugePage - 1);
        if (void* p = std::aligned_alloc(kHugePage, rounded)) {
            (void)::madvise(p, rounded, MADV_HUGEPAGE); // advice: without it the block still works
            return p;
        }
        return nullptr;
    }
    return std::malloc(n != 0 ? n : 1);
}
} // namespace

void* operator new(std::size_t n) {
    for (;;) {
        if (void* p = allocate(n)) return p;
        std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif
