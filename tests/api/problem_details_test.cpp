#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/error.hpp"
#include "core/deadline.hpp"
#include "core/planner.hpp"

namespace gridsweep::api {
namespace {

constexpr ErrorCode kEveryCode[] = {
    ErrorCode::kMalformedJson,    ErrorCode::kBadRequest,
    ErrorCode::kNotFound,         ErrorCode::kConflict,
    ErrorCode::kMethodNotAllowed, ErrorCode::kLengthRequired,
    ErrorCode::kBodyTooLarge,     ErrorCode::kUnsupportedMediaType,
    ErrorCode::kInvalidRequest,   ErrorCode::kQueueFull,
    ErrorCode::kNotReady,         ErrorCode::kDeadlineExceeded,
    ErrorCode::kInternal,
};

TEST(ProblemDetails, SerialisesAsRfc9457) {
  const auto problem =
      make_problem(ErrorCode::kInvalidRequest, "The request has 1 error.",
                   {{"/robots/1/start", "must be [row, col] inside the 40x40 map, got [40, 2]"}});
  const nlohmann::json expected = {
      {"type", "https://gridsweep.dev/problems/invalid-request"},
      {"title", "Invalid plan request"},
      {"status", 422},
      {"detail", "The request has 1 error."},
      {"errors",
       {{{"path", "/robots/1/start"}, {"message", "must be [row, col] inside the 40x40 map, got [40, 2]"}}}}};
  EXPECT_EQ(to_json(problem), expected);
}

TEST(ProblemDetails, AlwaysHasAnErrorsArray) {
  const auto document = to_json(make_problem(ErrorCode::kQueueFull, "Busy."));
  EXPECT_TRUE(document.at("errors").is_array());
  EXPECT_EQ(document.at("status"), 503);
}

TEST(ProblemDetails, GivesEachCodeItsOwnSlugAndTheDocumentedStatus) {
  std::set<std::string_view> slugs;
  for (ErrorCode code : kEveryCode) {
    EXPECT_TRUE(slugs.insert(slug(code)).second) << slug(code);
    EXPECT_FALSE(title(code).empty());
  }
  EXPECT_EQ(http_status(ErrorCode::kMalformedJson), 400);
  EXPECT_EQ(http_status(ErrorCode::kConflict), 409);
  EXPECT_EQ(http_status(ErrorCode::kBodyTooLarge), 413);
  EXPECT_EQ(http_status(ErrorCode::kUnsupportedMediaType), 415);
  EXPECT_EQ(http_status(ErrorCode::kInvalidRequest), 422);
  EXPECT_EQ(http_status(ErrorCode::kQueueFull), 503);
  EXPECT_EQ(http_status(ErrorCode::kDeadlineExceeded), 504);
  EXPECT_EQ(http_status(ErrorCode::kInternal), 500);
}

TEST(ProblemFromException, MapsADeadlineTo504) {
  const auto problem = problem_from_exception(std::make_exception_ptr(DeadlineExceeded()), 250);
  EXPECT_EQ(problem.code, ErrorCode::kDeadlineExceeded);
  EXPECT_EQ(problem.status(), 504);
  EXPECT_EQ(problem.detail, "planning took longer than 250 ms");
}

TEST(ProblemFromException, MapsUnreachableCellsTo422NamingThem) {
  const auto problem = problem_from_exception(std::make_exception_ptr(UnreachableCells(3, {0, 4})), 250);
  EXPECT_EQ(problem.status(), 422);
  EXPECT_EQ(problem.detail, "3 free cells, the first at [0, 4], cannot be reached from any robot start");
}

TEST(ProblemFromException, NeverLeaksTheExceptionText) {
  const std::string secret = "InvalidPlan: cell 17 at /home/lead/core/planner.cpp:88";
  for (const auto& error :
       {std::make_exception_ptr(InvalidPlan(secret)), std::make_exception_ptr(std::runtime_error(secret)),
        std::make_exception_ptr(std::invalid_argument(secret)),
        std::make_exception_ptr(std::logic_error(secret))}) {
    const auto problem = problem_from_exception(error, 250);
    EXPECT_EQ(problem.code, ErrorCode::kInternal);
    EXPECT_EQ(to_json(problem).dump().find("planner.cpp"), std::string::npos);
  }
}

}  // namespace
}  // namespace gridsweep::api
