#pragma once
// Errors raised by core functions when a documented precondition is broken.
// "Did not converge" or "no answer exists" is an empty optional or a flag in
// the result; a broken precondition (negative length, singular design) is loud.

#include <stdexcept>
#include <string>

namespace imualign {

// An argument outside its documented domain. The message names the argument
// and the value so a caller can show it to the user unchanged.
class PreconditionError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// A matrix that cannot be inverted to the accuracy the station needs.
// Carries the 2-norm condition number that was found.
class IllConditionedError : public std::runtime_error {
public:
    IllConditionedError(const std::string &what, double condition)
        : std::runtime_error(what), condition_(condition) {}
    double condition() const { return condition_; }

private:
    double condition_;
};

// Shortest decimal text that reads back to the same double ("0.2", not "0.200000").
std::string formatNumber(double value);

// Fixed-point text with `decimals` digits after the point ("0.020").
std::string formatFixed(double value, int decimals);

// value with `digits` significant digits (iostream general format: 0.6443, 1.581e-05).
std::string formatSignificant(double value, int digits);

// Throws PreconditionError("<what> = <value>: <rule>") unless ok.
void require(bool ok, const std::string &what, double value, const std::string &rule);

}  // namespace imualign
