// Negative test of the link-time heap guard: this image calls malloc, so linking it with the
// images' flags must fail (tests/cf2 builds it and expects "__wrap_malloc" in the error).
#include <cstdlib>

int main() {
    void* volatile p = std::malloc(16);
    return p == nullptr ? 1 : 0;
}
