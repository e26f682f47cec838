// Result<T>: the value of an operation on user input, or the one-line message explaining why it
// failed. Bad input from files and users travels as a Result; bugs are asserts (STYLE.md §7).
//
//   Result<Mesh> r = importObj("rock.obj");
//   if (!r) { std::fprintf(stderr, "error: %s\n", r.error().c_str()); return 2; }
//   Mesh mesh = std::move(*r);
#pragma once
#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace scree {

struct Error {
    std::string message;  // one line: "<file>: <what is wrong>"
};

inline Error makeError(std::string message) { return Error{std::move(message)}; }

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : mData(std::in_place_index<0>, std::move(value)) {}
    Result(Error error) : mData(std::in_place_index<1>, std::move(error)) {}

    bool ok() const { return mData.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { assert(ok()); return std::get<0>(mData); }
    const T& value() const& { assert(ok()); return std::get<0>(mData); }
    T&& value() && { assert(ok()); return std::get<0>(std::move(mData)); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T&& operator*() && { return std::move(*this).value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

    const std::string& error() const { assert(!ok()); return std::get<1>(mData).message; }
    Error takeError() { assert(!ok()); return std::get<1>(std::move(mData)); }

private:
    std::variant<T, Error> mData;
};

// Result<void>: success or an error.
struct Ok {};
using Status = Result<Ok>;
inline Status okStatus() { return Ok{}; }

}  // namespace scree
