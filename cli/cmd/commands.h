/* The subcommands of the chute program. Each takes argv[0] = its own name; returns an exit code. */
#ifndef CLI_COMMANDS_H
#define CLI_COMMANDS_H

int cmd_mc(int argc, char **argv);
int cmd_sim(int argc, char **argv);
int cmd_study(int argc, char **argv);
int cmd_atmosphere(int argc, char **argv);
int cmd_wind(int argc, char **argv);
int cmd_config_keys(int argc, char **argv);
int cmd_sensitivity(int argc, char **argv);
int cmd_carp(int argc, char **argv);
int cmd_merge(int argc, char **argv);  /* run_merge.c */
int cmd_report(int argc, char **argv); /* run_report.c: report.html of an output directory */

#endif
