// SPDX-License-Identifier: Apache-2.0
#pragma once
// Strict reading of one tinyxml2 element: the reader records every attribute and child it is
// asked for, and finish() rejects whatever was not asked for, listing what was. So the schema is
// just the reading code, and a misspelt name is an error instead of a silently kept default.
// Messages carry FILE:LINE, or the --set override that wrote the value into the DOM.
#include <hydrosim/input/InputError.h>
#include <hydrosim/input/Units.h>

#include <tinyxml2.h>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hydrosim {

// Where one DOM came from: its file, and which attributes and elements --set overrides wrote.
class XmlOrigin {
public:
    explicit XmlOrigin(std::string fileName) : fileName_(std::move(fileName)) {}
    const std::string& fileName() const { return fileName_; }

    void recordOverride(const tinyxml2::XMLElement* e, const std::string& attribute, const std::string& setText);
    void recordCreated(const tinyxml2::XMLElement* e, const std::string& setText);
    // "--set PATH=VALUE" that wrote the attribute / created the element, or "" if none did.
    std::string overrideOf(const tinyxml2::XMLElement* e, const std::string& attribute) const;
    std::string creatorOf(const tinyxml2::XMLElement* e) const;

    std::string at(int line) const { return line > 0 ? fileName_ + ":" + std::to_string(line) : fileName_; }
    std::string locate(const tinyxml2::XMLElement& e) const; // "--set ..." if created by one

private:
    std::string fileName_;
    std::map<std::pair<const tinyxml2::XMLElement*, std::string>, std::string> overrides_;
    std::map<const tinyxml2::XMLElement*, std::string> created_;
};

// One attribute as read (or defaulted), with what it takes to blame it in a message.
struct Field {
    std::string element;
    std::string attribute;
    std::string where; // "FILE:LINE" or "--set PATH=VALUE"
    std::string got; // "'text'" as written, or "the default 0.088 m"
    bool present = false;
    bool overridden = false;

    std::string name() const { return "<" + element + "> attribute '" + attribute + "'"; }
};

// Text from a file or the command line as a message shows it: on one line (control characters as
// \n, \t, \xHH) and cut after 120 characters with the full length given.
std::string shownText(const std::string& text);

// "WHERE: <e> attribute 'a': expected EXPECTED, got GOT" (without the name after a --set).
[[noreturn]] void fail(const Field& f, const std::string& expected);
// A check of f against other fields, which the message names with their locations. If one of the
// fields came from --set, that override is blamed: the bad value is its doing.
[[noreturn]] void failContradiction(const Field& f, const std::vector<Field>& others, const std::string& expected);

class ElementReader {
public:
    using ReadChild = std::function<void(ElementReader&)>;

    ElementReader(const tinyxml2::XMLElement& e, const XmlOrigin& origin);

    const tinyxml2::XMLElement& element() const { return e_; }
    const XmlOrigin& origin() const { return origin_; }
    std::string where() const { return origin_.locate(e_); }

    // Each of these consumes the attribute; an absent one leaves value unchanged.
    Field text(const char* attribute, std::string& value);
    Field quantity(const char* attribute, Dimension d, double& value, const Range& range = Range::any(),
                   bool allowInfinity = false);
    // A quantity in either of two dimensions (a bare number is in the first's SI unit); which is
    // set to 0 or 1, the one it is written in, when the attribute is present.
    Field quantityEither(const char* attribute, Dimension first, Dimension second, double& value, int& which,
                         const Range& range = Range::any());
    Field integer(const char* attribute, long long& value, long long low, long long high);
    Field integer(const char* attribute, int& value, long long low, long long high);
    Field integer(const char* attribute, std::uint64_t& value, long long low, long long high);
    Field boolean(const char* attribute, bool& value);
    template <class E> Field choice(const char* attribute, std::initializer_list<std::pair<const char*, E>> options,
                                    E& value, bool required = false) {
        std::vector<std::string> names;
        for (const auto& o : options) names.push_back(o.first);
        int index = -1;
        Field f = choiceIndex(attribute, names, index, required);
        if (index >= 0) value = (options.begin() + index)->second;
        return f;
    }
    Field choiceIndex(const char* attribute, const std::vector<std::string>& names, int& index, bool required);

    // A field for an attribute of a child element that is absent, for contradiction messages.
    Field absentField(const char* childElement, const char* attribute, const std::string& defaultValue) const;

    // Children, each at most once: read is called on it and then its reader's finish().
    bool child(const char* name, const ReadChild& read);
    void requiredChild(const char* name, const ReadChild& read);
    // Children that may repeat (a mechanism's actuators): each read in file order; their count.
    int children(const char* name, const ReadChild& read);
    // Consumes a child name without reading it: for elements that must not be there, whose
    // presence the caller reports as a contradiction. Returns the first such child or null.
    const tinyxml2::XMLElement* claimChild(const char* name);
    const tinyxml2::XMLElement* firstChildElement() const { return e_.FirstChildElement(); }

    // Errors for attributes, children and text not asked for.
    void finish();

    [[noreturn]] void failHere(const std::string& message) const;

private:
    Field makeField(const char* attribute, const std::string& defaultGot);
    const tinyxml2::XMLElement* uniqueChild(const char* name);

    const tinyxml2::XMLElement& e_;
    const XmlOrigin& origin_;
    std::vector<std::string> attributes_; // asked for, in order: the expected list in messages
    std::vector<std::string> children_;
};

} // namespace hydrosim
