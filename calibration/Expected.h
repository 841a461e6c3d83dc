#pragma once

#include "calibration/Error.h"

#include <optional>
#include <utility>
#include <variant>

namespace sc::calibration {

/**
 * @brief A value or an Error (std::expected is C++23; this is the part we need).
 *
 * `Expected<void>` carries only success or an Error.
 */
template<typename T> class Expected
{
public:
    Expected(T value)
        : m_data(std::move(value))
    { }
    Expected(Error error)
        : m_data(std::move(error))
    { }

    bool hasValue() const { return m_data.index() == 0; }
    explicit operator bool() const { return hasValue(); }

    T &value() & { return std::get<0>(m_data); }
    const T &value() const & { return std::get<0>(m_data); }
    T &&value() && { return std::get<0>(std::move(m_data)); }
    T *operator->() { return &value(); }
    const T *operator->() const { return &value(); }
    T &operator*() & { return value(); }
    const T &operator*() const & { return value(); }

    const Error &error() const { return std::get<1>(m_data); }

private:
    std::variant<T, Error> m_data;
};

template<> class Expected<void>
{
public:
    Expected() = default;
    Expected(Error error)
        : m_error(std::move(error))
    { }

    bool hasValue() const { return !m_error.has_value(); }
    explicit operator bool() const { return hasValue(); }
    const Error &error() const { return *m_error; }

private:
    std::optional<Error> m_error;
};

/// Shorthand for returning an error with just a message (and optionally its location).
inline Error makeError(QString message, QString file = {}, int line = 0, QString field = {})
{
    return Error {std::move(message), std::move(file), line, std::move(field)};
}

} // namespace sc::calibration
