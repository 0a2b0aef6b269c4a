#pragma once

#include <igtl_header.h>

#include <type_traits>

// OpenIGTLink 3 renamed the version field of its C headers (`version` -> `header_version`) and
// dropped IGTL_HEADER_VERSION for IGTL_HEADER_VERSION_1. EMTrust builds with Debian's 1.11 and,
// as a Slicer extension, with SlicerOpenIGTLink's 3.1 (cmake/EMTrustOpenIGTLink.cmake).
#ifndef IGTL_HEADER_VERSION
#define IGTL_HEADER_VERSION IGTL_HEADER_VERSION_1
#endif

namespace emtrust {

template <class Header, class = void>
struct HasHeaderVersionField : std::false_type {};
template <class Header>
struct HasHeaderVersionField<Header, std::void_t<decltype(Header::header_version)>>
    : std::true_type {};

// The version field of an igtl_header or igtl_image_header, whichever its name.
template <class Header>
auto& VersionField(Header& header) {
  if constexpr (HasHeaderVersionField<Header>::value) {
    return header.header_version;
  } else {
    return header.version;
  }
}

}  // namespace emtrust
