// SPDX-License-Identifier: Apache-2.0
// --set PATH=VALUE: checked, then written into a scenario's or a plant's DOM before validation,
// so that an override is read, ranged and blamed exactly like the file it changes.
#include <hydrosim/input/ReaderSupport.h>
#include <hydrosim/input/ScenarioElements.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/input/Units.h>
#include <hydrosim/input/XmlSchema.h>

#include <tinyxml2.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace hydrosim {

using tinyxml2::XMLElement;

std::vector<std::string> splitPath(const std::string& path) {
    std::vector<std::string> parts;
    std::size_t begin = 0;
    for (;;) {
        const std::size_t dot = path.find('.', begin);
        parts.push_back(path.substr(begin, dot - begin));
        if (dot == std::string::npos) return parts;
        begin = dot + 1;
    }
}

void applyOverride(XMLElement& start, XmlOrigin& origin, const std::vector<std::string>& elements,
                   const std::string& attribute, const std::string& value, const std::string& setText) {
    XMLElement* e = &start;
    for (const std::string& part : elements) {
        // "actuator[boom]": the <actuator name="boom">, which must exist (an override names it);
        // a <stroke>, which names its actuator instead, by that: "stroke[boom]".
        const std::size_t open = part.find('[');
        if (open != std::string::npos && part.back() == ']' && open > 0) {
            const std::string name = part.substr(0, open), key = part.substr(open + 1, part.size() - open - 2);
            const char* keyAttribute = name == "stroke" ? "actuator" : "name";
            XMLElement* c = e->FirstChildElement(name.c_str());
            while (c && !(c->Attribute(keyAttribute) && key == c->Attribute(keyAttribute)))
                c = c->NextSiblingElement(name.c_str());
            if (!c)
                throw InputError(setText + ": no <" + name + " " + keyAttribute + "=\"" + shownText(key) + "\"> in <" +
                                 e->Name() + ">");
            e = c;
            continue;
        }
        const std::string& name = part;
        XMLElement* c = e->FirstChildElement(name.c_str());
        if (c && c->NextSiblingElement(name.c_str())) {
            // Several of them: taking the first would change one the user may not have meant.
            const bool stroke = name == "stroke";
            const char* keyAttribute = stroke ? "actuator" : "name";
            std::string names;
            int n = 0;
            for (const XMLElement* x = c; x; x = x->NextSiblingElement(name.c_str()), ++n)
                names += std::string(n ? ", " : "") +
                         (x->Attribute(keyAttribute) ? shownText(x->Attribute(keyAttribute)) : "?");
            throw InputError(setText + ": <" + e->Name() + "> has " + std::to_string(n) + " <" + name + "> elements (" +
                             names + "): address one by its " + keyAttribute + ", " + name +
                             (stroke ? "[ACTUATOR]" : "[NAME]"));
        }
        if (!c) {
            c = e->InsertNewChildElement(name.c_str());
            origin.recordCreated(c, setText);
        }
        e = c;
    }
    e->SetAttribute(attribute.c_str(), value.c_str());
    origin.recordOverride(e, attribute, setText);
}

namespace {

[[noreturn]] void throwBadOverride(const std::string& text, const std::string& why = "") {
    throw InputError("--set " + shownText(text) +
                     ": expected PATH=VALUE with PATH dot-separated element names then the attribute "
                     "(e.g. controller.Ts=0.2ms)" +
                     why);
}

// The deepest path a scenario has is element.element.element.attribute; a path of thousands of
// parts would build as many nested elements before being rejected.
constexpr std::size_t kMaxPathParts = 6;

} // namespace

void checkOverride(const Override& o, const std::string& text) {
    const std::vector<std::string> parts = splitPath(o.path);
    if (parts.size() > kMaxPathParts)
        throwBadOverride(text, ", of at most " + std::to_string(kMaxPathParts) + " parts; this one has " +
                                   std::to_string(parts.size()));
    bool emptyPart = o.value.empty();
    for (const auto& part : parts) emptyPart = emptyPart || part.empty();
    if (emptyPart || o.path.find('=') != std::string::npos) throwBadOverride(text);
}

void applyOverrides(XMLElement& root, XmlOrigin& origin, const std::vector<Override>& overrides,
                    std::size_t skipParts) {
    for (const Override& o : overrides) {
        checkOverride(o, o.path + "=" + o.value);
        std::vector<std::string> elements = splitPath(o.path);
        const std::string attribute = elements.back();
        elements.pop_back();
        if (skipParts > elements.size())
            throw std::logic_error("applyOverrides: a path shorter than the parts to skip");
        elements.erase(elements.begin(), elements.begin() + std::ptrdiff_t(skipParts));
        // Shown shortened: a path or value of kilobytes would make every message that blames it as long.
        applyOverride(root, origin, elements, attribute, o.value, "--set " + shownText(o.path + "=" + o.value));
    }
}

Override parseOverride(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throwBadOverride(text);
    const Override o{trim(text.substr(0, eq)), trim(text.substr(eq + 1))};
    checkOverride(o, text);
    return o;
}

} // namespace hydrosim
