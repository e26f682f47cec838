// Content hashes for caches (not for security): 64-bit FNV-1a over bytes, written as 16 hex digits.
// A cache entry is keyed by the hash of everything that made it and checked by the hash of what
// it holds, so an edit to any input, or a corrupt file, is noticed.
//
//   Hash64 h; h.add(meshBytes); h.add("level=5"); std::string key = h.hex();
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace scree {

class Hash64 {
public:
    Hash64& add(std::string_view bytes) {
        for (unsigned char c : bytes) {
            mState ^= c;
            mState *= 0x100000001B3ull;
        }
        // A separator so ("ab","c") and ("a","bc") differ.
        mState ^= 0xFF;
        mState *= 0x100000001B3ull;
        return *this;
    }
    template <class T>
    Hash64& addValue(const T& v) {
        return add(std::string_view(reinterpret_cast<const char*>(&v), sizeof v));
    }
    uint64_t value() const { return mState; }
    std::string hex() const {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(mState));
        return buf;
    }

private:
    uint64_t mState = 0xCBF29CE484222325ull;
};

inline std::string hashHex(std::string_view bytes) { return Hash64().add(bytes).hex(); }

}  // namespace scree
