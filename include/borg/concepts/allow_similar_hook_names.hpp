// borg/concepts/allow_similar_hook_names.hpp - the way out of borg's check
// of an implementation's member names.
//
// A member of an implementation whose name is one edit away from a hook
// that the implementation does not have (udpate, Update, on_Stop, onStart:
// see borg/detail/similar_hook_names.hpp) is a build error, since borg
// would never call it. When such a name is meant, say so for that type:
//
//   struct robot::approach_object_1 {
//       static constexpr bool borg_allow_similar_names = true;
//       void on_stat(auto& ctx);   // not a hook: a helper of update
//       void update(auto& ctx);
//   };
//
// or, for a type you cannot change, specialise the trait:
//
//   template <> struct borg::allow_similar_hook_names<vendor::arm_driver> {
//       static constexpr bool value = true;
//   };
#pragma once

namespace borg {

template <class T>
struct allow_similar_hook_names {
    static constexpr bool value = requires { requires T::borg_allow_similar_names; };
};

}  // namespace borg
