/* bridge_modes.c - a program linked against the bridgedyn library: reads a
 * bridge file (library vehicles come from the installed rules/, found by the
 * library next to itself), prints the library version and the first natural
 * frequencies.
 *
 * Build against an installed bridgedyn:
 *   cc bridge_modes.c $(pkg-config --cflags --libs bridgedyn) -o bridge_modes
 * or with CMake (CMakeLists.txt here): find_package(bridgedyn).
 */
#include <stdio.h>
#include <stdlib.h>

#include "bridgedyn/error.h"
#include "bridgedyn/input.h"
#include "bridgedyn/modes.h"
#include "bridgedyn/sim.h"
#include "bridgedyn/version.h"

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: %s BRIDGE.json\n", argv[0]);
    return 2;
  }
  /* The headers compiled against and the library run with must agree. */
  if (bd_version_number() != BD_VERSION_NUMBER) {
    fprintf(stderr, "headers %s, library %s\n", BD_VERSION_STRING, bd_version());
    return 9;
  }
  bd_errors_returned(); /* a GSL error comes back as a status, not an abort */
  bd_error err;
  bd_error_init(&err);
  bd_model *model = malloc(sizeof *model); /* large: on the heap */
  if (!model) return 8;
  bd_modes *modes = NULL;
  bd_status st = bd_input_load(argv[1], model, &err);
  if (st == BD_OK) {
    bd_modes_params p = bd_sim_modes_params(model);
    st = bd_modes_solve(&model->bridge, &p, &modes, &err);
  }
  if (st != BD_OK) {
    char msg[2 * BD_ERROR_MESSAGE_MAX];
    bd_error_format(&err, msg, sizeof msg);
    fprintf(stderr, "bridge_modes: %s\n", msg);
    free(model);
    return bd_status_exit_code(st);
  }
  printf("bridgedyn %s, %s: %zu modes\n", bd_version(), model->source_file, bd_modes_count(modes));
  for (size_t i = 0; i < bd_modes_count(modes) && i < 3; i++)
    printf("f%zu = %.4f Hz\n", i + 1, bd_modes_frequency(modes, i));
  bd_modes_free(modes);
  free(model);
  return 0;
}
