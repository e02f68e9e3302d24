"""Design review: declarative checks over other analyses' results, verdicts, comparison, JUnit."""
