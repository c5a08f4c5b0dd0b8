// Tests added by the work on issue 11 (see the file's owner).
#include <gtest/gtest.h>
