/* Private: import of a wheelset modal data file (modes_io.c; format in docs/wheelset.md). Never installed. */
#ifndef VTGEAR_SRC_WHEELSET_MODES_IO_H
#define VTGEAR_SRC_WHEELSET_MODES_IO_H

#include <stddef.h>
#include "vtgear/wheelset.h"

/* Read the modal file into a new wheelset (rigid: modes dropped). nkeep: modes kept (<= file's). */
int vtg__ws_read_file(vtg_context *ctx, const char *path, size_t nkeep, int rigid, vtg_wheelset **out);

#endif
