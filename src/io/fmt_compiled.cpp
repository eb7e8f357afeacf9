// fmt's compiled part, built once: for the static executable, which cannot link Debian's shared libfmt
// (Debian ships no static one). Header-only fmt would compile its formatting core again in every
// translation unit that prints; here format-inl.h's functions are defined once, with the templates that
// fmt/format.h declares for char instantiated beside them.
#include <fmt/format-inl.h>

FMT_BEGIN_NAMESPACE
namespace detail {

template auto dragonbox::to_decimal(float x) noexcept -> dragonbox::decimal_fp<float>;
template auto dragonbox::to_decimal(double x) noexcept -> dragonbox::decimal_fp<double>;
template locale_ref::locale_ref(const std::locale& loc);
template auto locale_ref::get<std::locale>() const -> std::locale;
template auto thousands_sep_impl(locale_ref) -> thousands_sep_result<char>;
template auto decimal_point_impl(locale_ref) -> char;

} // namespace detail
FMT_END_NAMESPACE
