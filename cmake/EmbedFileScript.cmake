# Script mode helper of EmbedFile.cmake: writes the bytes of INPUT as a hex
# array so that any content (quotes, non-ASCII) survives unchanged.
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hexlen)
math(EXPR size "${hexlen} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE "${OUTPUT}" "// Generated from ${INPUT}; do not edit.\n#include <string_view>\nnamespace tmsarch::embedded {\nnamespace {\nconstexpr unsigned char data[] = {${bytes} 0};\n}\nstd::string_view ${SYMBOL}() { return {reinterpret_cast<const char*>(data), ${size}}; }\n}\n")
