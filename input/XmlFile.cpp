// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/input/XmlFile.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace hydrosim {

namespace fs = std::filesystem;

bool readInputFile(const std::string& path, std::string& text, std::string& why) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) {
        why = ec ? ec.message() : std::strerror(ENOENT);
        return false;
    }
    if (fs::is_directory(st)) {
        why = "is a directory";
        return false;
    }
    if (!fs::is_regular_file(st)) {
        why = "is not a regular file (a device, pipe or socket)";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        why = std::strerror(errno);
        return false;
    }
    // Read in chunks up to one byte past the limit: the memory follows the file's real length
    // (a file may grow after the status check), never the limit's 16 MiB.
    text.clear();
    char chunk[1 << 16];
    while (text.size() <= kMaxInputFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
        text.append(chunk, std::size_t(in.gcount()));
    if (text.size() > kMaxInputFileBytes) {
        why = "is larger than " + std::to_string(kMaxInputFileBytes >> 20) +
              " MiB, more than any input file of hydrosim's";
        return false;
    }
    return true;
}

std::string xmlErrorInWords(tinyxml2::XMLError e) {
    using namespace tinyxml2;
    switch (e) {
        case XML_ERROR_PARSING_ELEMENT: return "an element is malformed (a missing '>' or '/>', or a bad name)";
        case XML_ERROR_PARSING_ATTRIBUTE:
            return "an attribute is malformed (a missing '=' or quote, or a '<' in its value)";
        case XML_ERROR_PARSING_TEXT: return "text between elements is malformed (a stray '<' or '&')";
        case XML_ERROR_PARSING_CDATA: return "a CDATA section is not closed";
        case XML_ERROR_PARSING_COMMENT: return "a comment is not closed ('-->' is missing)";
        case XML_ERROR_PARSING_DECLARATION: return "the <?xml ...?> declaration is malformed";
        case XML_ERROR_PARSING_UNKNOWN: return "a '<!' construct that is not a comment or CDATA";
        case XML_ERROR_EMPTY_DOCUMENT: return "the file holds no element (it is empty or only whitespace and comments)";
        case XML_ERROR_MISMATCHED_ELEMENT: return "an element is closed by another element's end tag, or not at all";
        case XML_ELEMENT_DEPTH_EXCEEDED: return "elements are nested too deeply";
        default: return std::string("the XML cannot be read (") + XMLDocument::ErrorIDToName(e) + ")";
    }
}

int lineAt(const std::string& text, std::size_t offset) {
    return 1 + int(std::count(text.begin(), text.begin() + std::ptrdiff_t(offset), '\n'));
}

// A NUL byte ends tinyxml2's strings (so "5&#0; nm" read as "5", and anything after a NUL in the
// file was ignored), and it decodes character references to code points XML does not allow. The
// file must be UTF-8, which UTF-16 is not.
void checkXmlCharacters(const std::string& text, const XmlOrigin& origin) {
    if (text.size() >= 2 && ((text[0] == '\xff' && text[1] == '\xfe') || (text[0] == '\xfe' && text[1] == '\xff')))
        throw InputError(origin.fileName() + ": is UTF-16; hydrosim reads its input files as UTF-8 (or ASCII) XML");
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
        throw InputError(origin.at(lineAt(text, nul)) + ": a NUL byte at offset " + std::to_string(nul) +
                         ", which XML does not allow");
    for (std::size_t at = text.find("&#"); at != std::string::npos; at = text.find("&#", at + 2)) {
        const std::size_t end = text.find(';', at);
        if (end == std::string::npos || end - at > 12) continue; // malformed: tinyxml2 reports it
        const bool hex = text[at + 2] == 'x';
        const std::string digits = text.substr(at + (hex ? 3 : 2), end - at - (hex ? 3 : 2));
        if (digits.empty() ||
            digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") != std::string::npos)
            continue;
        const unsigned long c = std::stoul(digits, nullptr, hex ? 16 : 10);
        const bool allowed = c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
                             (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
        if (!allowed)
            throw InputError(origin.at(lineAt(text, at)) + ": the character reference '" +
                             text.substr(at, end - at + 1) + "' is not a character XML allows");
    }
}

void parseXml(tinyxml2::XMLDocument& dom, const std::string& text, const XmlOrigin& origin) {
    checkXmlCharacters(text, origin);
    if (dom.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
        throw InputError(origin.at(dom.ErrorLineNum()) + ": malformed XML: " + xmlErrorInWords(dom.ErrorID()));
    if (!dom.RootElement()) // only a declaration, comments or whitespace: valid to tinyxml2
        throw InputError(origin.fileName() + ": malformed XML: " + xmlErrorInWords(tinyxml2::XML_ERROR_EMPTY_DOCUMENT));
}

} // namespace hydrosim
