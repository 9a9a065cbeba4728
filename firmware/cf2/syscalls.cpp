// C/C++ runtime stubs for a heap-free image.
//
// Nothing in the flight stack allocates, but the language still names a few runtime hooks:
//  - a class with a virtual destructor (fw::Hal) gets a "deleting destructor" in its vtable
//    that calls operator delete, although no object is ever created with new. libstdc++'s
//    operator delete calls free(), which would drag the allocator in, so these definitions
//    replace it and trap if they are ever reached;
//  - a pure virtual call and static destructor registration (the image never exits, so
//    destructors of statics are never run).
// malloc, free, _sbrk & co. are deliberately NOT defined: the link wraps them (see
// CMakeLists.txt), so any reference fails the build.
#include <cstddef>

#include "firmware/cf2/board.hpp"

void operator delete(void* /*p*/) noexcept {
    ns::cf2::boardFault();
}
void operator delete(void* /*p*/, std::size_t /*size*/) noexcept {
    ns::cf2::boardFault();
}
void operator delete[](void* /*p*/) noexcept {
    ns::cf2::boardFault();
}
void operator delete[](void* /*p*/, std::size_t /*size*/) noexcept {
    ns::cf2::boardFault();
}

extern "C" {

void* __dso_handle = nullptr;

int __cxa_atexit(void (* /*fn*/)(void*), void* /*arg*/, void* /*dso*/) {
    return 0;
}

[[noreturn]] void __cxa_pure_virtual() {
    ns::cf2::boardFault();
}

[[noreturn]] void abort() {
    ns::cf2::boardFault();
}

}  // extern "C"
