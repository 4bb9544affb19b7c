/* bridgedyn/error.h - status codes and the error record.
 *
 * Every fallible function returns a bd_status and fills a caller-owned
 * bd_error.  The first error recorded wins: later calls to bd_error_set on a
 * record that already holds an error leave it unchanged, so the innermost,
 * most specific message reaches the user.
 *
 * The status list is one X-macro so that the enum, the names and the CLI exit
 * codes cannot drift apart (after SUNDIALS' sundials_errors.h).
 */
#ifndef BRIDGEDYN_ERROR_H
#define BRIDGEDYN_ERROR_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* X(name, exit code of the CLI, short description) */
#define BD_STATUS_LIST(X)                                                        \
  X(BD_OK, 0, "success")                                                         \
  X(BD_ERR_USAGE, 2, "command-line usage error")                                 \
  X(BD_ERR_INPUT, 3, "invalid input file (syntax, key, type, unit or value)")    \
  X(BD_ERR_IO, 4, "file could not be read or written")                           \
  X(BD_ERR_NUMERIC, 5, "numerical failure (eigen solver, non-finite result)")    \
  X(BD_ERR_RULES, 6, "invalid rules file")                                       \
  X(BD_ERR_REPORT, 7, "report generation failed")                                \
  X(BD_ERR_NOMEM, 8, "out of memory")                                            \
  X(BD_ERR_INTERNAL, 9, "internal error (please report)")                        \
  X(BD_ERR_PARTIAL, 10, "completed, but some study entries or tasks failed (marked in the outputs)")

typedef enum {
#define BD_X_ENUM(name, code, desc) name,
  BD_STATUS_LIST(BD_X_ENUM)
#undef BD_X_ENUM
  BD_STATUS_COUNT
} bd_status;

#define BD_ERROR_WHERE_MAX 256
#define BD_ERROR_MESSAGE_MAX 768

/* The error record.  Caller-owned (usually on the stack); initialise with
 * bd_error_init().  `where` is a JSON path ("$.bridge.spans[1]") or a
 * function/module name for numerical errors; `file` the input file if any.
 * A longer file name keeps its end after "..."; a longer message ends in
 * "..." (never silently cut). */
typedef struct {
  bd_status code;
  char file[BD_ERROR_WHERE_MAX];
  char where[BD_ERROR_WHERE_MAX];
  char message[BD_ERROR_MESSAGE_MAX];
} bd_error;

void bd_error_init(bd_error *err);

/* Record an error unless one is already recorded (first error wins).  Returns
 * `code` so that callers can write `return bd_error_set(err, ...);`.
 * err may be NULL (the error is then dropped). */
bd_status bd_error_set(bd_error *err, bd_status code, const char *where,
                       const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Set the file name shown with the error, if not already set. */
void bd_error_set_file(bd_error *err, const char *file);

/* "file: where: message" into buf (always NUL-terminated). */
void bd_error_format(const bd_error *err, char *buf, size_t size);

/* GSL errors come back as BD_ERR_NUMERIC statuses: the library checks every
 * GSL status, but GSL's default error handler aborts the process before a
 * failing GSL call returns.  This turns that default off
 * (gsl_set_error_handler_off) unless the program has installed a handler of
 * its own, which is kept.  The handler is process-global: call it once,
 * before threads start.  bd_job_open calls it (job.h); a program that calls
 * the core API without a job calls it itself, as the CLI does. */
void bd_errors_returned(void);

const char *bd_status_name(bd_status code);
const char *bd_status_description(bd_status code);
int bd_status_exit_code(bd_status code);

#ifdef __cplusplus
}
#endif

#endif
