// A parameter evaluated for a behavior whose parameter struct is another.
#include "schema.hpp"

using namespace cf;

struct other_params {
    bool urgent{};
};

struct environment {
// expect: borg condition: 'self.<parameter>' is evaluated for a behavior whose parameter struct is not the one the parameter belongs to
#ifdef BORG_EXPECT_FAILURE
    other_params p{};
    const other_params& params() const { return p; }
#else
    cf::params p{};
    const cf::params& params() const { return p; }
#endif
};

constexpr auto urgent = borg::param<"urgent", &params::urgent>;

int main() {
    const environment env;
    return urgent.eval(env).value ? 1 : 0;
}
