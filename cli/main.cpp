#include "cli/commands.h"

int main(int argc, char** argv) { return mrknee::cli::main(argc, argv); }
