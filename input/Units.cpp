// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/input/Units.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace hydrosim {

namespace {

// SI value = (number shifted by pow10 decimal places) * numerator / denominator. The shift is done
// on the decimal text, so "904.78 mm2" gives exactly the double of the literal 904.78e-6 and
// "19 L/min" exactly 19e-3 / 60, as the same numbers written in C++ would.
struct Unit {
    const char* token;
    int pow10 = 0;
    double numerator = 1.0;
    double denominator = 1.0;
};

struct DimensionInfo {
    Dimension dimension;
    const char* name;
    std::vector<Unit> units; // the first is the SI unit a bare number is in
};

const std::vector<DimensionInfo>& table() {
    static const std::vector<DimensionInfo> t = {
        {Dimension::Dimensionless, "dimensionless number", {}},
        {Dimension::Length, "length", {{"m"}, {"mm", -3}, {"um", -6}, {"nm", -9}}},
        {Dimension::Area, "area", {{"m2"}, {"mm2", -6}, {"cm2", -4}}},
        {Dimension::Volume, "volume", {{"m3"}, {"L", -3}, {"cm3", -6}, {"mm3", -9}}},
        {Dimension::Flow, "flow", {{"m3/s"}, {"L/min", -3, 1.0, 60.0}}},
        {Dimension::Pressure, "pressure", {{"Pa"}, {"kPa", 3}, {"MPa", 6}, {"bar", 5}}},
        {Dimension::Time, "time", {{"s"}, {"ms", -3}, {"us", -6}}},
        {Dimension::Mass, "mass", {{"kg"}, {"g", -3}}},
        {Dimension::Force, "force", {{"N"}, {"kN", 3}}},
        {Dimension::Stiffness, "stiffness", {{"N/m"}}},
        {Dimension::Damping, "damping", {{"N*s/m"}}},
        {Dimension::InverseVelocity, "inverse velocity", {{"s/m"}}},
        {Dimension::AngularFrequency, "angular frequency", {{"rad/s"}, {"Hz", 0, 2.0 * M_PI}}},
        {Dimension::Voltage, "voltage", {{"V"}, {"mV", -3}}},
        {Dimension::Leakage, "leakage coefficient", {{"m3/(s*Pa)"}, {"m5/(N*s)"}}},
        {Dimension::Rate, "rate", {{"1/s"}}},
        {Dimension::ProportionalGain, "proportional gain", {{"V/m"}}},
        {Dimension::IntegralGain, "integral gain", {{"V/(m*s)"}}},
        {Dimension::Acceleration, "acceleration", {{"m/s2"}}},
        {Dimension::RateSquared, "squared rate", {{"1/s2"}}},
        {Dimension::VoltPerAcceleration, "command per acceleration", {{"V*s2/m"}}},
        {Dimension::VoltPerForce, "command per force", {{"V/N"}}},
        {Dimension::Angle, "angle", {{"rad"}, {"deg", 0, M_PI, 180.0}}},
    };
    return t;
}

const DimensionInfo& info(Dimension d) {
    for (const auto& i : table())
        if (i.dimension == d) return i;
    throw std::logic_error("Units: dimension missing from the table");
}

std::string withArticle(const std::string& noun) {
    return (std::string("aeiou").find(noun[0]) != std::string::npos ? "an " : "a ") + noun;
}

// Decimal text times 10^pow10, rounded once.
double shifted(const std::string& number, int pow10) {
    if (pow10 == 0) return std::strtod(number.c_str(), nullptr);
    const auto e = number.find_first_of("eE");
    const std::string mantissa = number.substr(0, e);
    // strtol saturates at LONG_MIN/MAX for an exponent of twenty digits; adding pow10 to that would
    // overflow. Beyond 10^±100000 every double is 0 or infinite, as strtod makes the bare number.
    const long exponent = e == std::string::npos ? 0 : std::strtol(number.c_str() + e + 1, nullptr, 10);
    const long bounded = std::clamp(exponent, -100000L, 100000L);
    return std::strtod((mantissa + "e" + std::to_string(bounded + pow10)).c_str(), nullptr);
}

} // namespace

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

const char* siUnit(Dimension d) {
    const auto& i = info(d);
    return i.units.empty() ? "" : i.units.front().token;
}

std::string dimensionNoun(Dimension d) { return withArticle(info(d).name); }

std::string describeDimension(Dimension d, bool finite) {
    const auto& i = info(d);
    const std::string noun = withArticle((finite ? "finite " : "") + std::string(i.name));
    if (i.units.empty()) return noun + " (no unit)";
    if (i.units.size() == 1) return noun + " in " + i.units.front().token + " (the unit may be omitted)";
    std::string list;
    for (const auto& u : i.units) list += (list.empty() ? "" : ", ") + std::string(u.token);
    return noun + " in one of " + list + " (a bare number is in " + i.units.front().token + ")";
}

std::string formatQuantity(double si, Dimension d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", si);
    const std::string unit = siUnit(d);
    return unit.empty() ? buf : buf + (" " + unit);
}

double toUnit(double si, Dimension d, const std::string& unit) {
    for (const Unit& u : info(d).units)
        if (unit == u.token) return si * u.denominator / u.numerator * std::pow(10.0, -u.pow10);
    throw std::logic_error("toUnit: " + unit + " is not a unit of " + dimensionNoun(d));
}

double parseQuantity(const std::string& rawText, Dimension d, bool allowInfinity) {
    const std::string text = trim(rawText);
    const DimensionInfo& dim = info(d);
    const char* begin = text.c_str();
    char* end = nullptr;
    const double plain = std::strtod(begin, &end);
    const std::string number(begin, static_cast<const char*>(end));
    const std::string unitToken = trim(end);
    // strtod also reads hexadecimal floats; only decimal numbers and inf are meant to be written.
    const bool decimal = number.find_first_not_of("+-.0123456789eE") == std::string::npos;
    if (number.empty() || std::isnan(plain) || (!decimal && !std::isinf(plain)))
        throw QuantityError(describeDimension(d));

    double value = plain;
    if (!unitToken.empty()) {
        const auto u =
            std::find_if(dim.units.begin(), dim.units.end(), [&](const Unit& unit) { return unitToken == unit.token; });
        if (u == dim.units.end()) throw QuantityError(describeDimension(d));
        value = (std::isinf(plain) ? plain : shifted(number, u->pow10)) * u->numerator / u->denominator;
    }
    if (std::isinf(value) && !allowInfinity) throw QuantityError(describeDimension(d, /*finite=*/true));
    return value;
}

long long parseInteger(const std::string& rawText) {
    const std::string text = trim(rawText);
    const std::size_t digits = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
    if (text.size() == digits || text.find_first_not_of("0123456789", digits) != std::string::npos)
        throw QuantityError("an integer");
    errno = 0;
    const long long v = std::strtoll(text.c_str(), nullptr, 10);
    if (errno == ERANGE) throw QuantityError("an integer within the 64-bit range");
    return v;
}

bool Range::contains(double x) const {
    const bool aboveLow = x > low || (lowInclusive && x == low);
    const bool belowHigh = x < high || (highInclusive && x == high);
    return aboveLow && belowHigh;
}

std::string Range::describe(Dimension d) const {
    const std::string unit = siUnit(d);
    const std::string suffix = unit.empty() ? "" : " " + unit;
    auto num = [](double x) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", x);
        return std::string(buf);
    };
    if (std::isinf(low) && std::isinf(high)) return "";
    if (std::isinf(high)) return (lowInclusive ? ">= " : "> ") + num(low) + suffix;
    if (std::isinf(low)) return (highInclusive ? "<= " : "< ") + num(high) + suffix;
    return "in " + std::string(lowInclusive ? "[" : "(") + num(low) + ", " + num(high) + (highInclusive ? "]" : ")") +
           suffix;
}

} // namespace hydrosim
