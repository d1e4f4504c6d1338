// The live view's page (core/live/assets/index.html), embedded at build time
// (cmake/EmbedFile.cmake): one file with its script and style inline, so the
// page needs nothing from the network.
#ifndef MONOCLE_LIVE_SRC_LIVE_PAGE_HPP
#define MONOCLE_LIVE_SRC_LIVE_PAGE_HPP

#include <string_view>

namespace monocle::live_detail {

std::string_view live_page_html() noexcept;

}  // namespace monocle::live_detail

#endif
