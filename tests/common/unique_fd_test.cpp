#include "satyrr/common/unique_fd.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <utility>

namespace {

using satyrr::UniqueFd;

bool is_open(int fd) { return ::fcntl(fd, F_GETFD) != -1; }

// A fresh descriptor (the read end of a pipe; the write end is closed at once).
int open_fd() {
  int p[2];
  if (::pipe(p) != 0) return -1;
  ::close(p[1]);
  return p[0];
}

TEST(UniqueFd, default_and_negative_own_nothing) {
  const UniqueFd none;
  EXPECT_FALSE(none.valid());
  EXPECT_EQ(none.get(), -1);
  const UniqueFd failed(-5);
  EXPECT_FALSE(failed.valid());
  EXPECT_EQ(failed.get(), -1);
}

TEST(UniqueFd, closes_its_descriptor_when_destroyed) {
  const int fd = open_fd();
  ASSERT_GE(fd, 0);
  {
    const UniqueFd owner(fd);
    EXPECT_TRUE(owner.valid());
    EXPECT_EQ(owner.get(), fd);
    EXPECT_TRUE(is_open(fd));
  }
  EXPECT_FALSE(is_open(fd));
}

TEST(UniqueFd, move_transfers_ownership_and_move_assignment_closes_the_previous_one) {
  const int a = open_fd();
  const int b = open_fd();
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  UniqueFd first(a);
  UniqueFd second(std::move(first));
  EXPECT_FALSE(first.valid());  // NOLINT(bugprone-use-after-move): moved-from state is specified
  EXPECT_EQ(second.get(), a);
  EXPECT_TRUE(is_open(a));
  UniqueFd third(b);
  third = std::move(second);
  EXPECT_FALSE(is_open(b)) << "the descriptor third owned before is closed";
  EXPECT_EQ(third.get(), a);
  EXPECT_TRUE(is_open(a));
  third = UniqueFd();
  EXPECT_FALSE(is_open(a));
}

TEST(UniqueFd, reset_closes_and_takes_the_new_one_release_gives_it_up_unclosed) {
  const int a = open_fd();
  const int b = open_fd();
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  UniqueFd owner(a);
  owner.reset(b);
  EXPECT_FALSE(is_open(a));
  EXPECT_EQ(owner.get(), b);
  owner.reset(b);  // the same descriptor again: kept open
  EXPECT_TRUE(is_open(b));
  const int released = owner.release();
  EXPECT_EQ(released, b);
  EXPECT_FALSE(owner.valid());
  owner.reset();
  EXPECT_TRUE(is_open(b)) << "a released descriptor is the caller's";
  ::close(b);
}

}  // namespace
