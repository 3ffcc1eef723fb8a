/*
 * The chute tool's numeric CSV tables (lib/config/csvtable.c: atmosphere and mean-wind profiles
 * given as files). The first byte picks the column set: the atmosphere's (2 required, 2
 * optional) or the mean wind's (3 required, 1 optional).
 */
#include <stdlib.h>
#include <string.h>
#include "csvtable.h"
#include "fuzz_util.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    static const char *const atm[] = {"altitude_m", "density_kg_m3", "pressure_Pa", "temperature_K"};
    static const char *const wind[] = {"altitude_m", "east_m_s", "north_m_s", "up_m_s"};
    const int is_wind = data[0] & 1;
    const char *path = fuzz_write_file("table.csv", data + 1, size - 1);
    if (!path) return 0;
    cfg_table t;
    char err[512] = "";
    int rc = csvtable_read(path, is_wind ? wind : atm, is_wind ? 3 : 2, 1 + !is_wind, &t, err, sizeof err);
    if (rc != 0 && !err[0]) abort(); /* a failure says why */
    cfg_table_free(&t);
    return 0;
}
