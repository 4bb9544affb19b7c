/* vehicle_io_impl.h - private to the io layer: the general vehicle layout
 * parser of vehicle_io.c on an already parsed cJSON tree, and its key
 * tables (input.c lists them for the schema test). */
#ifndef BRIDGEDYN_VEHICLE_IO_IMPL_H
#define BRIDGEDYN_VEHICLE_IO_IMPL_H

#include <cjson/cJSON.h>

#include "bridgedyn/error.h"
#include "bridgedyn/units.h"
#include "bridgedyn/vehicle.h"

/* Keys of one body, axle, suspension, tyre and joint object (NULL-ended). */
extern const char *const bd_vio_keys_body[];
extern const char *const bd_vio_keys_axle[];
extern const char *const bd_vio_keys_suspension[];
extern const char *const bd_vio_keys_tyre[];
extern const char *const bd_vio_keys_joint[];
/* Keys of a library file's top level. */
extern const char *const bd_vio_keys_library[];

/* Read "bodies", "axles" and optional "joints" of the object j (whose other
 * keys the caller has checked) at JSON path `path` into *out (n_* and
 * arrays; name untouched).  No bd_vehicle_check (the caller runs it). */
bd_status bd_vio_parse_layout(const cJSON *j, const char *path, const bd_units *u,
                              bd_vehicle *out, bd_error *err);

/* bd_vehicle_io_load with a converter already allocated. */
bd_status bd_vio_load_file(const char *path, const bd_units *u, bd_vehicle *out, char *name,
                           size_t name_size, bd_error *err);

#endif
