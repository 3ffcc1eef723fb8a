/* The configuration as resolved (defaults filled in), as a JSON object: what a run really used. */
#ifndef CLI_CONFIGJSON_H
#define CLI_CONFIGJSON_H
#include "config.h"
#include "json.h"

void config_write_json(json_w *w, const char *key, const cli_config *cfg);
/* Also used by `chute --help`-style listings. */
const char *config_distribution_name(int distribution);

#endif
