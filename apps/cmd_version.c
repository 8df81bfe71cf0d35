/* vtgear version [--json]. No case, parameters or output files: its own two options, not cli_parse_options. */
#include <string.h>
#include "cli.h"
#include "rows.h"

int cmd_version(int argc, char **argv)
{
  int json = 0;
  for (int i = 1; i < argc; ++i) {
    if (cli_is_help(argv[i])) {
      printf("usage: vtgear version [--json]\n  Print the library version, ABI version and BLAS provider.\n");
      return 0;
    }
    if (strcmp(argv[i], "--json") == 0) json = 1;
    else return cli_usage_error("version", "unknown option '%s' (see --help)", argv[i]);
  }
  cli_rows o;
  cli_rows_init(&o);
  cli_rows_text(&o, "version", vtg_version_string());
  cli_rows_int(&o, "abi_version", vtg_abi_version());
  cli_rows_text(&o, "build_id", vtg_build_id());
  cli_rows_int(&o, "hdf5", vtg_output_has_hdf5());
  cli_rows_text(&o, "blas", vtg_blas_provider());
  if (json) cli_rows_print_json(&o);
  else
    printf("libvtgear %s (ABI %d)\nbuild: %s\nBLAS: %s\nHDF5 output: %s\n", cli_rows_str(&o, "version"),
           (int)cli_rows_value(&o, "abi_version"), cli_rows_str(&o, "build_id"), cli_rows_str(&o, "blas"),
           cli_rows_value(&o, "hdf5") != 0 ? "yes" : "no");
  return 0;
}
