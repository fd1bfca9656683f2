// An environment whose params() returns the parameter struct by value: a
// string parameter would be a view into a temporary.
#include "schema.hpp"

using namespace cf;

constexpr auto object = borg::param<"object", &params::object>;

struct environment {
    cf::params p{.urgent = true, .object = "cup"};
// expect: borg condition: env.params() must return a reference to the parameter struct
#ifdef BORG_EXPECT_FAILURE
    cf::params params() const { return p; }
#else
    const cf::params& params() const { return p; }
#endif
};

int main() {
    const environment env;
    return (object == "cup").eval(env).value ? 0 : 1;
}
