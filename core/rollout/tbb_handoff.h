#pragma once
// TbbTask and TbbJoin: the ordering oneTBB guarantees, told to ThreadSanitizer.
//
// Debian's libtbb is not instrumented, so TSan sees none of its task queues and waits:
// not that a task's functor, built (copied, split off) on one thread, happens before its
// run on the thread that takes the task, nor that every body of a parallel_for happens
// before parallel_for returns. Each roll-out would then read as racing with whoever
// made its task, in pronk's own frames, which tests/tsan.supp must never silence.
//
// TbbTask wraps a parallel_for body or an enqueued functor. oneTBB copies a body when it
// splits a range (and moves an enqueued functor into its task) on the thread that then
// publishes the task; each such copy says "release" on its own address once it is built,
// and its call, or a copy made from it, says "acquire" on the same address. That is
// exactly the edge oneTBB makes: from the thread that made this copy to the thread that
// takes its task. Two bodies get no order
// from each other's copies, so a race between two roll-outs is still reported. (oneTBB
// recycles task memory, so a copy may inherit an older copy's release at the same
// address: at worst an extra edge, never a false report.)
//
// TbbJoin: every call of the bodies that carry it says "release" when it ends (also when
// it throws), and the thread that waited for them says joined() after parallel_for
// returned.
// Outside a TSan build all of this is empty.
#include <utility>

#if defined(__SANITIZE_THREAD__)
#include <sanitizer/tsan_interface.h>
#define PRONK_TSAN_RELEASE(address) __tsan_release(const_cast<void*>(static_cast<const void*>(address)))
#define PRONK_TSAN_ACQUIRE(address) __tsan_acquire(const_cast<void*>(static_cast<const void*>(address)))
#else
#define PRONK_TSAN_RELEASE(address) ((void)(address))
#define PRONK_TSAN_ACQUIRE(address) ((void)(address))
#endif

namespace pronk::rollout {

class TbbJoin {
 public:
  // On the waiting thread, once oneTBB says all the bodies are done.
  void joined() { PRONK_TSAN_ACQUIRE(&done_); }

 private:
  template <class F>
  friend class TbbTask;
  char done_ = 0;  // only its address matters: TSan's synchronisation object
};

template <class F>
class TbbTask {
 public:
  explicit TbbTask(F f, TbbJoin* join = nullptr) : f_(std::move(f)), join_(join) { PRONK_TSAN_RELEASE(this); }
  // A copy is made from a copy the copying thread got from oneTBB too (a split of a task
  // it took): acquire the source first.
  TbbTask(const TbbTask& o) : f_(handed(o).f_), join_(o.join_) { PRONK_TSAN_RELEASE(this); }
  TbbTask(TbbTask&& o) : f_(std::move(handed(o).f_)), join_(o.join_) { PRONK_TSAN_RELEASE(this); }
  TbbTask& operator=(const TbbTask&) = delete;

  // const: oneTBB calls both kinds of functor through a const object.
  template <class... Args>
  void operator()(Args&&... args) const {
    PRONK_TSAN_ACQUIRE(this);
    const Ended ended{join_};
    f_(std::forward<Args>(args)...);
  }

 private:
  template <class T>
  static T& handed(T& o) {
    PRONK_TSAN_ACQUIRE(&o);
    return o;
  }
  struct Ended {
    TbbJoin* join;
    ~Ended() {
      if (join) PRONK_TSAN_RELEASE(&join->done_);
    }
  };
  F f_;
  TbbJoin* join_;
};

}  // namespace pronk::rollout

#undef PRONK_TSAN_RELEASE
#undef PRONK_TSAN_ACQUIRE
