// fmt's compiled part, built into odesim: Debian ships fmt as a shared library only (no libfmt.a), and a
// static odesim (CMakeLists.txt, ODESIM_STATIC) links no shared library. format-inl.h defines fmt's
// out-of-line functions; what is a template there is instantiated here for char, the only character type
// odesim formats. (Built only with ODESIM_STATIC; the other builds link the shared libfmt.)
#include <fmt/format-inl.h>

FMT_BEGIN_NAMESPACE
namespace detail {
template auto dragonbox::to_decimal(float x) noexcept -> dragonbox::decimal_fp<float>;
template auto dragonbox::to_decimal(double x) noexcept -> dragonbox::decimal_fp<double>;
template locale_ref::locale_ref(const std::locale& loc);
template auto locale_ref::get<std::locale>() const -> std::locale;
template auto thousands_sep_impl(locale_ref) -> thousands_sep_result<char>;
template auto decimal_point_impl(locale_ref) -> char;
template void buffer<char>::append(const char*, const char*);
template void vformat_to(buffer<char>&, string_view, basic_format_args<FMT_BUFFER_CONTEXT(char)>, locale_ref);
} // namespace detail
FMT_END_NAMESPACE
