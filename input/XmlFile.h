// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reading hydrosim's XML input files (scenarios, plants, URDF mechanisms) before any schema: the
// file whole within a size limit, the characters tinyxml2 would pass silently, and the DOM, every
// failure an InputError on one line naming the file and, where there is one, the line.
#include <hydrosim/input/InputError.h>
#include <hydrosim/input/XmlSchema.h> // XmlOrigin

#include <tinyxml2.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace hydrosim {

// Input files are small text files: anything else (a device such as /dev/zero that never ends, a
// FIFO that blocks, a huge file) is refused before it is opened or read whole.
constexpr std::uintmax_t kMaxInputFileBytes = 16u << 20;

// Reads the regular file at path whole into text; false, with why in words, if it is missing, not
// a regular file, unreadable or larger than kMaxInputFileBytes.
bool readInputFile(const std::string& path, std::string& text, std::string& why);

// tinyxml2's error codes, as what to look for in the file.
std::string xmlErrorInWords(tinyxml2::XMLError e);

// The 1-based line of text that holds the character at offset.
int lineAt(const std::string& text, std::size_t offset);

// What tinyxml2 would pass silently: a NUL byte, a character reference to a code point XML does
// not allow, UTF-16. InputError "FILE:LINE: ..." for the first.
void checkXmlCharacters(const std::string& text, const XmlOrigin& origin);

// checkXmlCharacters, then text parsed into dom: InputError "FILE:LINE: malformed XML: ..." if
// tinyxml2 cannot read it, "FILE: malformed XML: ..." if it holds no element.
void parseXml(tinyxml2::XMLDocument& dom, const std::string& text, const XmlOrigin& origin);

} // namespace hydrosim
