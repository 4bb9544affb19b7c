/* text_util.h - private: bounded formatting into fixed report strings of the
 * core's result structs (truncation is silent: these are labels and notes). */
#ifndef BD_TEXT_UTIL_H
#define BD_TEXT_UTIL_H

#include <stddef.h>

/* vsnprintf into dst[size]. */
void bd_text_put(char *dst, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Append to dst[size], with `sep` between the old and the new text when dst is
 * not empty. */
void bd_text_append(char *dst, size_t size, const char *sep, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

#endif
