/*
 * The chute tool's config loader (lib/config/config.c, config_load) on a whole YAML text: default
 * config, the file over it, free. The loader prints its errors (silenced here, see
 * fuzz_util.h) and returns 0 or -1; either is fine, a crash, leak or hang is not. The file
 * sits in DIR/cfg with the project's tables in DIR/data, so the examples' relative CSV paths
 * resolve. (The tool is owned by cli/; this harness only calls it.)
 */
#include <stdlib.h>
#include "config.h"
#include "fuzz_util.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    fuzz_quiet_stderr();
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_file("config.yaml", data, size);
    if (!path) return 0;
    cli_config cfg;
    if (config_default(&cfg) != 0) return 0;
    config_load(&cfg, path);
    config_free(&cfg);
    return 0;
}
