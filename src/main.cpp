// odesim: the command line, with interrupted runs cleaned up (no temporary file left behind).
#include "cli/app.hpp"
#include "io/output_file.hpp"

int main(int argc, char** argv) {
    odesim::remove_temporaries_on_signal();
    return odesim::cli::run_odesim(argc, argv);
}
