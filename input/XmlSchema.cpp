// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/input/XmlSchema.h>

#include <algorithm>
#include <cstdio>
#include <climits>

namespace hydrosim {

std::string shownText(const std::string& text) {
    constexpr std::size_t kShown = 120;
    std::string out;
    for (std::size_t i = 0; i < text.size() && out.size() < kShown; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c == '\r') out += "\\r";
        else if (c < 0x20 || c == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02X", c);
            out += buf;
        } else out += char(c);
    }
    if (out.size() >= kShown && text.size() > kShown) out += "... (" + std::to_string(text.size()) + " bytes)";
    return out;
}

using tinyxml2::XMLElement;

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

void remember(std::vector<std::string>& names, const char* name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.emplace_back(name);
}

bool contains(const std::vector<std::string>& names, const char* name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

} // namespace

// ---- XmlOrigin ------------------------------------------------------------------------------

void XmlOrigin::recordOverride(const XMLElement* e, const std::string& attribute, const std::string& setText) {
    overrides_[{e, attribute}] = setText;
}

void XmlOrigin::recordCreated(const XMLElement* e, const std::string& setText) { created_[e] = setText; }

std::string XmlOrigin::overrideOf(const XMLElement* e, const std::string& attribute) const {
    const auto it = overrides_.find({e, attribute});
    return it == overrides_.end() ? "" : it->second;
}

std::string XmlOrigin::creatorOf(const XMLElement* e) const {
    const auto it = created_.find(e);
    return it == created_.end() ? "" : it->second;
}

std::string XmlOrigin::locate(const XMLElement& e) const {
    const std::string creator = creatorOf(&e);
    return creator.empty() ? at(e.GetLineNum()) : creator;
}

// ---- messages -------------------------------------------------------------------------------

void fail(const Field& f, const std::string& expected) {
    const std::string subject = f.overridden ? "" : f.name() + ": ";
    throw InputError(f.where + ": " + subject + "expected " + expected + ", got " + f.got);
}

void failContradiction(const Field& f, const std::vector<Field>& others, const std::string& expected) {
    const auto set = std::find_if(others.begin(), others.end(), [](const Field& o) { return o.overridden; });
    const Field* blamed = f.overridden || set == others.end() ? &f : &*set;
    std::string context;
    for (const Field& o : others)
        context += (context.empty() ? "" : "; ") + o.name() + " at " + o.where + " is " + o.got;
    std::string head;
    if (blamed != &f) head = blamed->where + ": " + f.name() + " at " + f.where + ": ";
    else head = f.where + ": " + (f.overridden ? "" : f.name() + ": ");
    throw InputError(head + "expected " + expected + " (" + context + "), got " + f.got);
}

// ---- ElementReader --------------------------------------------------------------------------

ElementReader::ElementReader(const XMLElement& e, const XmlOrigin& origin) : e_(e), origin_(origin) {}

void ElementReader::failHere(const std::string& message) const { throw InputError(where() + ": " + message); }

Field ElementReader::makeField(const char* attribute, const std::string& defaultGot) {
    remember(attributes_, attribute);
    const tinyxml2::XMLAttribute* a = e_.FindAttribute(attribute);
    Field f;
    f.element = e_.Name();
    f.attribute = attribute;
    f.present = a != nullptr;
    f.got = a ? "'" + shownText(a->Value()) + "'" : defaultGot;
    const std::string setText = origin_.overrideOf(&e_, attribute);
    f.overridden = !setText.empty();
    // The attribute's own line: for an element spread over several lines it is the exact one.
    f.where = f.overridden ? setText : a ? origin_.at(a->GetLineNum()) : where();
    return f;
}

Field ElementReader::absentField(const char* childElement, const char* attribute,
                                 const std::string& defaultValue) const {
    Field f;
    f.element = childElement;
    f.attribute = attribute;
    f.where = where();
    f.got = "the default " + defaultValue;
    return f;
}

Field ElementReader::text(const char* attribute, std::string& value) {
    Field f = makeField(attribute, "the default '" + value + "'");
    if (f.present) value = e_.Attribute(attribute);
    return f;
}

Field ElementReader::quantity(const char* attribute, Dimension d, double& value, const Range& range,
                              bool allowInfinity) {
    Field f = makeField(attribute, "the default " + formatQuantity(value, d));
    if (!f.present) return f;
    double v = 0;
    try {
        v = parseQuantity(e_.Attribute(attribute), d, allowInfinity);
    } catch (const QuantityError& e) {
        fail(f, e.what());
    }
    if (!range.contains(v)) fail(f, dimensionNoun(d) + " " + range.describe(d));
    value = v;
    return f;
}

Field ElementReader::quantityEither(const char* attribute, Dimension first, Dimension second, double& value, int& which,
                                    const Range& range) {
    Field f = makeField(attribute, "the default " + formatQuantity(value, first));
    if (!f.present) return f;
    double v = 0;
    int w = 0;
    try {
        v = parseQuantity(e_.Attribute(attribute), first);
    } catch (const QuantityError&) {
        try {
            v = parseQuantity(e_.Attribute(attribute), second);
            w = 1;
        } catch (const QuantityError&) {
            fail(f, describeDimension(first) + ", or " + describeDimension(second));
        }
    }
    const Dimension d = w ? second : first;
    if (!range.contains(v)) fail(f, dimensionNoun(d) + " " + range.describe(d));
    value = v;
    which = w;
    return f;
}

Field ElementReader::integer(const char* attribute, long long& value, long long low, long long high) {
    Field f = makeField(attribute, "the default " + std::to_string(value));
    if (!f.present) return f;
    long long v = 0;
    try {
        v = parseInteger(e_.Attribute(attribute));
    } catch (const QuantityError& e) {
        fail(f, e.what());
    }
    if (v < low || v > high)
        fail(f, high == LLONG_MAX ? "an integer >= " + std::to_string(low)
                                  : "an integer from " + std::to_string(low) + " to " + std::to_string(high));
    value = v;
    return f;
}

Field ElementReader::integer(const char* attribute, int& value, long long low, long long high) {
    long long v = value;
    Field f = integer(attribute, v, std::max<long long>(low, INT_MIN), std::min<long long>(high, INT_MAX));
    value = static_cast<int>(v);
    return f;
}

Field ElementReader::integer(const char* attribute, std::uint64_t& value, long long low, long long high) {
    long long v = static_cast<long long>(value);
    Field f = integer(attribute, v, std::max<long long>(low, 0), high);
    value = static_cast<std::uint64_t>(v);
    return f;
}

Field ElementReader::boolean(const char* attribute, bool& value) {
    Field f = makeField(attribute, std::string("the default ") + (value ? "true" : "false"));
    if (!f.present) return f;
    const std::string v = e_.Attribute(attribute);
    if (v != "true" && v != "false") fail(f, "true or false");
    value = v == "true";
    return f;
}

Field ElementReader::choiceIndex(const char* attribute, const std::vector<std::string>& names, int& index,
                                 bool required) {
    Field f = makeField(attribute, "the default");
    if (!f.present) {
        if (required) throw InputError(f.where + ": " + f.name() + " is required: expected one of " + joined(names));
        return f;
    }
    const auto it = std::find(names.begin(), names.end(), e_.Attribute(attribute));
    if (it == names.end()) fail(f, "one of " + joined(names));
    index = static_cast<int>(it - names.begin());
    return f;
}

const XMLElement* ElementReader::uniqueChild(const char* name) {
    remember(children_, name);
    const XMLElement* first = e_.FirstChildElement(name);
    if (first)
        if (const XMLElement* second = first->NextSiblingElement(name))
            throw InputError(origin_.locate(*second) + ": duplicate element <" + name + "> in <" + e_.Name() +
                             "> (the first is at " + origin_.locate(*first) + ")");
    return first;
}

bool ElementReader::child(const char* name, const ReadChild& read) {
    const XMLElement* c = uniqueChild(name);
    if (!c) return false;
    ElementReader r(*c, origin_);
    read(r);
    r.finish();
    return true;
}

void ElementReader::requiredChild(const char* name, const ReadChild& read) {
    const XMLElement* c = uniqueChild(name);
    if (!c) failHere("missing required element <" + std::string(name) + "> in <" + e_.Name() + ">");
    // An override may create an optional element, never stand in for a missing required one.
    const std::string creator = origin_.creatorOf(c);
    if (!creator.empty())
        throw InputError(creator + ": <" + e_.Name() + "> at " + where() + " has no <" + name +
                         ">, which is required and cannot be created by an override");
    child(name, read);
}

int ElementReader::children(const char* name, const ReadChild& read) {
    remember(children_, name);
    int n = 0;
    for (const XMLElement* c = e_.FirstChildElement(name); c; c = c->NextSiblingElement(name), ++n) {
        ElementReader r(*c, origin_);
        read(r);
        r.finish();
    }
    return n;
}

const XMLElement* ElementReader::claimChild(const char* name) {
    remember(children_, name);
    return e_.FirstChildElement(name);
}

void ElementReader::finish() {
    for (const tinyxml2::XMLAttribute* a = e_.FirstAttribute(); a; a = a->Next()) {
        if (contains(attributes_, a->Name())) continue;
        const std::string setText = origin_.overrideOf(&e_, a->Name());
        const std::string loc = setText.empty() ? origin_.at(a->GetLineNum()) : setText;
        const std::string expected = attributes_.empty() ? "<" + std::string(e_.Name()) + "> takes no attributes"
                                                         : "expected one of: " + joined(attributes_);
        throw InputError(loc + ": unknown attribute '" + a->Name() + "' on <" + e_.Name() + ">; " + expected);
    }
    for (const tinyxml2::XMLNode* n = e_.FirstChild(); n; n = n->NextSibling()) {
        if (const XMLElement* c = n->ToElement()) {
            if (contains(children_, c->Name())) continue;
            const std::string expected = children_.empty() ? "<" + std::string(e_.Name()) + "> takes no child elements"
                                                           : "expected one of: " + joined(children_);
            throw InputError(origin_.locate(*c) + ": unknown element <" + c->Name() + "> in <" + e_.Name() + ">; " +
                             expected);
        }
        if (n->ToText())
            throw InputError(origin_.at(n->GetLineNum()) + ": unexpected text '" + shownText(trim(n->Value())) +
                             "' in <" + e_.Name() + ">; values go in attributes");
    }
}

} // namespace hydrosim
