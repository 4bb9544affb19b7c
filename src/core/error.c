/* error.c - the bd_error record: first error wins. */
#include "bridgedyn/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

void bd_errors_returned(void) {
  gsl_error_handler_t *own = gsl_set_error_handler_off();
  if (own) gsl_set_error_handler(own); /* the program's own: put back */
}

void bd_error_init(bd_error *err) {
  if (!err) return;
  memset(err, 0, sizeof *err);
  err->code = BD_OK;
}

bd_status bd_error_set(bd_error *err, bd_status code, const char *where,
                       const char *fmt, ...) {
  if (!err || err->code != BD_OK) return code;
  err->code = code;
  snprintf(err->where, sizeof err->where, "%s", where ? where : "");
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(err->message, sizeof err->message, fmt, ap);
  va_end(ap);
  if (n >= (int)sizeof err->message) /* cut: say so rather than end mid-word */
    memcpy(err->message + sizeof err->message - 4, "...", 4);
  return code;
}

void bd_error_set_file(bd_error *err, const char *file) {
  if (!err || !file || err->file[0]) return;
  size_t n = strlen(file);
  if (n < sizeof err->file) {
    memcpy(err->file, file, n + 1);
    return;
  }
  /* too long: keep its end, the file's own name, after "..." */
  snprintf(err->file, sizeof err->file, "...%s", file + n - (sizeof err->file - 4));
}

void bd_error_format(const bd_error *err, char *buf, size_t size) {
  if (!buf || size == 0) return;
  if (!err) {
    buf[0] = '\0';
    return;
  }
  const char *sep1 = err->file[0] ? ": " : "";
  const char *sep2 = err->where[0] ? ": " : "";
  snprintf(buf, size, "%s%s%s%s%s", err->file, sep1, err->where, sep2,
           err->message);
}

static const char *const status_names[] = {
#define BD_X_NAME(name, code, desc) #name,
    BD_STATUS_LIST(BD_X_NAME)
#undef BD_X_NAME
};
static const char *const status_desc[] = {
#define BD_X_DESC(name, code, desc) desc,
    BD_STATUS_LIST(BD_X_DESC)
#undef BD_X_DESC
};
static const int status_exit[] = {
#define BD_X_EXIT(name, code, desc) code,
    BD_STATUS_LIST(BD_X_EXIT)
#undef BD_X_EXIT
};

const char *bd_status_name(bd_status code) {
  return (code >= 0 && code < BD_STATUS_COUNT) ? status_names[code] : "BD_UNKNOWN";
}
const char *bd_status_description(bd_status code) {
  return (code >= 0 && code < BD_STATUS_COUNT) ? status_desc[code] : "unknown status";
}
int bd_status_exit_code(bd_status code) {
  return (code >= 0 && code < BD_STATUS_COUNT) ? status_exit[code] : 9;
}
