// SPDX-License-Identifier: Apache-2.0
#pragma once
// Every plant field declared once: its element and attribute, what it holds (a quantity with its
// dimension and physical range, a whole number, a flag or a choice), where it goes in PlantSpec,
// its default (PlantSpec's own, never written here again) and one line of documentation. The
// plant reader, its range checks, the --set paths (plant.ELEMENT.ATTRIBUTE) and the parameter
// table of docs/scenario-files.md are all made from this table; a test compares that document's
// table with plantParameterTable(). The checks across fields (fs >= fc, Ps > Pr, ...) stay
// with the element readers in input/PlantReader.cpp.
#include <hydrosim/input/ScenarioElements.h> // PlantFields
#include <hydrosim/input/ScenarioSpec.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/input/XmlSchema.h>

#include <functional>
#include <string>
#include <vector>

namespace hydrosim {

enum class ParameterKind { Quantity, Integer, Boolean, Choice };

// Which cylinder type a <cylinder> attribute belongs to; the other type's are refused.
enum class CylinderScope { Any, DoubleRod, SingleRod };

struct PlantParameter {
    const char* element = "";
    const char* attribute = "";
    ParameterKind kind = ParameterKind::Quantity;
    Dimension dimension = Dimension::Dimensionless; // Quantity
    Range range = Range::any(); // Quantity: the SI values accepted
    bool allowInfinity = false; // Quantity: "inf" accepted (bristle_rate_cap)
    long long low = 0, high = 0; // Integer: the values accepted
    std::vector<const char*> options; // Choice: the names, in the order of their enum's values
    CylinderScope scope = CylinderScope::Any;
    bool requiredForSingleRod = false; // a single rod's dead volumes: no default makes sense
    // The member it sets. Null for a quantity that its element's reader combines with others
    // (a single rod's bore and rod, or area1 and area2, give its two areas).
    std::function<double&(PlantSpec&)> quantity;
    std::function<int&(PlantSpec&)> integer; // Integer
    std::function<bool&(PlantSpec&)> flag; // Boolean
    std::function<int(PlantSpec&)> getChoice; // Choice: the index of the enum's value
    std::function<void(PlantSpec&, int)> setChoice;
    Field PlantFields::*field = nullptr; // where the field as read is kept for checks, if any
    const char* shownUnit = ""; // the unit the documentation gives its default in ("" = SI)
    const char* doc = ""; // one line: what it is, with its symbol

    std::string path() const { return std::string(element) + "." + attribute; }
    bool appliesTo(bool doubleRod) const {
        return scope == CylinderScope::Any || (scope == CylinderScope::DoubleRod) == doubleRod;
    }
};

// The table, in reading order (which the "expected one of" lists of messages follow).
const std::vector<PlantParameter>& plantParameters();
// The plant's elements, in the table's order.
std::vector<std::string> plantElements();
// The row of element.attribute; std::logic_error if the table has none (a reader's mistake).
const PlantParameter& plantParameter(const std::string& element, const std::string& attribute);

// Reads row's attribute from e (its element) into target, checked against the row's range.
Field readQuantityParameter(ElementReader& e, const PlantParameter& row, double& target);
// Reads row's attribute into p's member, whatever its kind.
Field readPlantParameter(ElementReader& e, const PlantParameter& row, PlantSpec& p);
// The default of row as text ("30 kg", "'double_rod'"), from a default-constructed PlantSpec.
std::string defaultText(const PlantParameter& row, bool shown);

// The documentation's parameter table (markdown), made from the table: what
// `hydrosim parameters` prints and docs/scenario-files.md holds.
std::string plantParameterTable();

} // namespace hydrosim
