/**
 * @brief   The `isr` subcommands. Each takes the arguments after its name and returns the exit code.
 */
#ifndef isrCommands_h
#define isrCommands_h

int isrDemo(int argc, char** argv);
int isrConvert(int argc, char** argv);
int isrInfo(int argc, char** argv);
int isrVerify(int argc, char** argv);
int isrBench(int argc, char** argv);
int isrColormaps(int argc, char** argv);
int isrProbe(int argc, char** argv);
int isrStats(int argc, char** argv);
int isrCompare(int argc, char** argv);

#endif
