/* Forced ahead of every firmware source (-include). Newlib 3.3's <complex.h> lacks csinl and
 * ccosl, which GCC's <tgmath.h> names when it picks sin/cos by type; declaring them lets the
 * flight core's type-generic calls compile. They are never called: the flight core passes float,
 * so sinf and cosf are chosen at compile time. */
#ifndef LEME_FW_NEWLIB_TGMATH_H
#define LEME_FW_NEWLIB_TGMATH_H

#include <complex.h>

long double complex csinl(long double complex z);
long double complex ccosl(long double complex z);

#endif
