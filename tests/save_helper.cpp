// Test helper for AtomicSaveTest: writes FILE with SIZE copies of the byte MARK through
// writeFileAtomic (the kill test SIGKILLs it at random points, with SCREE_TEST_WRITE_DELAY_US).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/FileIO.h"

int main(int argc, char** argv) {
    if (argc != 4) return 2;
    std::string data(std::strtoul(argv[2], nullptr, 10), argv[3][0]);
    scree::Status s = scree::writeFileAtomic(argv[1], data);
    if (!s) {
        std::fprintf(stderr, "error: %s\n", s.error().c_str());
        return 1;
    }
    return 0;
}
