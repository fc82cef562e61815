// GoogleTest main for every Keelson test executable. In solver tests floating-point
// exceptions for
// invalid operations, division by zero and overflow are trapped, so a NaN or Inf
// fails the test at the line that makes it (as AMR-Wind's tests do).
#include <cfenv>
#include <cstdlib>

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
#ifdef KEELSON_TRAP_FPE
    if (std::getenv("KEELSON_NO_FPE_TRAP") == nullptr) {
        feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    }
#endif
    return RUN_ALL_TESTS();
}
