// SPDX-License-Identifier: Apache-2.0
#pragma once
// Quantities in input files: "NUMBER" (SI) or "NUMBER UNIT", checked against the physical
// dimension the field has. The accepted units live in one table (Units.cpp) and are printed in
// every error, so a user never has to guess a spelling.
#include <cmath>
#include <stdexcept>
#include <string>

namespace hydrosim {

enum class Dimension {
    Dimensionless,
    Length, // m
    Area, // m2
    Volume, // m3
    Flow, // m3/s
    Pressure, // Pa
    Time, // s
    Mass, // kg
    Force, // N
    Stiffness, // N/m
    Damping, // N*s/m
    InverseVelocity, // s/m: Stribeck shape factors, Hunt-Crossley contact damping
    AngularFrequency, // rad/s
    Voltage, // V
    Leakage, // m3/(s*Pa)
    Rate, // 1/s
    ProportionalGain, // V/m
    IntegralGain, // V/(m*s)
    Acceleration, // m/s2
    RateSquared, // 1/s2
    VoltPerAcceleration, // V*s2/m: the paper's k3s
    VoltPerForce, // V/N: k3s in physical units
    Angle, // rad
};

// A text that is not a quantity of the wanted dimension. what() is the "expected ..." phrase,
// e.g. "a mass in one of kg, g (a bare number is in kg)", for the caller to put a location on.
class QuantityError : public std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// text without leading and trailing XML whitespace (space, tab, CR, LF).
std::string trim(const std::string& text);

// The SI value of text. NaN is always rejected; infinity only when allowInfinity.
double parseQuantity(const std::string& text, Dimension d, bool allowInfinity = false);
// A whole number written as one ("2", "-1"; not "2.5" or "2e0").
long long parseInteger(const std::string& text);

const char* siUnit(Dimension d); // "" for Dimensionless
std::string dimensionNoun(Dimension d); // "a mass", "an angular frequency"
// "a mass in one of kg, g (a bare number is in kg)"; finite: "a finite mass ..."
std::string describeDimension(Dimension d, bool finite = false);
std::string formatQuantity(double si, Dimension d); // "0.044 m"
// si in one of d's units ("mm" for a length: 0.044 -> 44); std::logic_error for a unit d has not.
double toUnit(double si, Dimension d, const std::string& unit);

// Allowed interval of an SI value, for the check and for the message ("> 0 kg", "in (0, 0.1]").
struct Range {
    double low = -INFINITY, high = INFINITY;
    bool lowInclusive = true, highInclusive = true;

    static Range any() { return {}; }
    static Range positive() { return {0.0, INFINITY, false, true}; }
    static Range nonNegative() { return {0.0, INFINITY, true, true}; }
    static Range between(double lo, bool loIncl, double hi, bool hiIncl) { return {lo, hi, loIncl, hiIncl}; }

    bool contains(double x) const;
    std::string describe(Dimension d) const;
};

} // namespace hydrosim
