// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one error every input reader throws, on its own so that the XML layer below the loader
// (input/XmlSchema.h, input/XmlFile.h) can throw it without including the loader.
#include <stdexcept>
#include <string>

namespace hydrosim {

// Bad input. The message is one line:
//   "FILE:LINE: <element> attribute 'name': expected ..., got '...'"
//   "FILE: ..."               when there is no line (file not found)
//   "--set PATH=VALUE: ..."   when the offending value came from an override
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// load()'s result; an InputError from it whose message does not name file (an override's names
// the override, not the file it failed to apply to) is thrown again as "FILE: " and the message.
template <class Load> auto loadNamingFile(const std::string& file, Load&& load) -> decltype(load()) {
    try {
        return load();
    } catch (const InputError& e) {
        const std::string what = e.what();
        if (what.find(file) != std::string::npos) throw;
        throw InputError(file + ": " + what);
    }
}

} // namespace hydrosim
