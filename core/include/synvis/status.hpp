// Errors as values: the library never aborts a host simulation.
#pragma once
#include <string>
#include <utility>
#include <variant>

namespace synvis {

// What went wrong, in the three tiers of docs/design.md (misuse is an assert, not an Error).
enum class ErrorKind {
    BadInput,     // a scene, option or size the caller can fix   -> exit code 2
    Unavailable,  // no usable context, back end or capability    -> exit code 3
    GlFailure,    // a GL error, shader compile/link failure       -> exit code 1
    Internal      // anything else                                -> exit code 1
};

struct Error {
    ErrorKind kind = ErrorKind::Internal;
    std::string message;  // qualified: "egl: eglInitialize failed: EGL_NOT_INITIALIZED"
};

inline Error badInput(std::string m) { return {ErrorKind::BadInput, std::move(m)}; }
inline Error unavailable(std::string m) { return {ErrorKind::Unavailable, std::move(m)}; }
inline Error glFailure(std::string m) { return {ErrorKind::GlFailure, std::move(m)}; }
inline Error internalError(std::string m) { return {ErrorKind::Internal, std::move(m)}; }

int exitCodeFor(ErrorKind kind);

// A value or an Error (C++17 has no std::expected).
template <class T>
class [[nodiscard]] Result {
public:
    Result(T result) : v_(std::move(result)) {}
    Result(Error failure) : v_(std::move(failure)) {}
    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() { return std::get<0>(v_); }
    const T& value() const { return std::get<0>(v_); }
    T& operator*() { return value(); }
    const T& operator*() const { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    const Error& error() const { return std::get<1>(v_); }

private:
    std::variant<T, Error> v_;
};

// Success or an Error.
class [[nodiscard]] Status {
public:
    Status() = default;
    Status(Error failure) : error_(std::move(failure)), failed_(true) {}
    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    const Error& error() const { return error_; }

private:
    Error error_;
    bool failed_ = false;
};

}  // namespace synvis

// Early return of a failed Status/Result from a function returning Status or Result<U>.
#define SYNVIS_TRY(expr)                                 \
    do {                                                 \
        auto&& synvis_try_ = (expr);                     \
        if (!synvis_try_.ok()) return synvis_try_.error(); \
    } while (0)
