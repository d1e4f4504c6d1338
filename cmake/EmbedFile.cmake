# cmake -DIN=<file> -DOUT=<file.cpp> -DNAMESPACE=<ns> -DFUNCTION=<name> -P EmbedFile.cmake
# Writes a .cpp whose <ns>::<name>() returns IN's bytes as a std::string_view:
# an asset kept as a real file in the repository, compiled into the binary
# (the live view's page, core/live/assets/).
file(READ "${IN}" _hex HEX)
string(LENGTH "${_hex}" _hex_length)
math(EXPR _size "${_hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," _bytes "${_hex}")
string(REGEX REPLACE "(('\\\\x[0-9a-f][0-9a-f]',){16})" "\\1\n    " _bytes "${_bytes}")
set(_text "// Generated from ${IN} by cmake/EmbedFile.cmake; do not edit.
#include <string_view>

namespace ${NAMESPACE} {
namespace {
constexpr char kBytes[] = {
    ${_bytes}'\\0'};
}  // namespace

std::string_view ${FUNCTION}() noexcept { return {kBytes, ${_size}}; }

}  // namespace ${NAMESPACE}
")
file(WRITE "${OUT}.tmp" "${_text}")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
