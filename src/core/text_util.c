/* text_util.c - bounded formatting helpers for the core's report strings. */
#include "text_util.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void bd_text_put(char *dst, size_t size, const char *fmt, ...) {
  if (!dst || size == 0) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(dst, size, fmt, ap);
  va_end(ap);
}

void bd_text_append(char *dst, size_t size, const char *sep, const char *fmt, ...) {
  if (!dst || size == 0) return;
  size_t n = strlen(dst);
  if (n > 0 && sep) {
    snprintf(dst + n, size - n, "%s", sep);
    n = strlen(dst);
  }
  if (n + 1 >= size) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(dst + n, size - n, fmt, ap);
  va_end(ap);
}
