// shadelab-view: the program behind `shadelab view`, which execs it (apps/cli/main.cpp). It is
// a program of its own so that only it links the window's libraries. Same exit codes and error
// lines as shadelab.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/error_exit.h"
#include "viewer/view_command.h"

int main(int argc, char** argv) {
    try {
        return shadelab::runViewCommand(std::vector<std::string>(argv + 1, argv + argc));
    } catch (...) {
        return shadelab::reportCurrentException(std::cerr);
    }
}
