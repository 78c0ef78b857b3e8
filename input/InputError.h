// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one error every input reader throws, on its own so that the XML layer below the loader
// (input/XmlSchema.h, input/XmlFile.h) can throw it without including the loader.
#include <stdexcept>

namespace hydrosim {

// Bad input. The message is one line:
//   "FILE:LINE: <element> attribute 'name': expected ..., got '...'"
//   "FILE: ..."               when there is no line (file not found)
//   "--set PATH=VALUE: ..."   when the offending value came from an override
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace hydrosim
