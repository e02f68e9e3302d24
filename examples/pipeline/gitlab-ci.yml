# GitLab CI job: the same gate; GitLab shows the JUnit report in the merge request.
design-review:
  image: python:3.11-slim
  rules:
    - changes: ["designs/**/*.json", "review/checks.json"]
  script:
    - pip install gearvib
    - git fetch origin "$CI_MERGE_REQUEST_TARGET_BRANCH_NAME"
    - git show "origin/$CI_MERGE_REQUEST_TARGET_BRANCH_NAME:designs/gearbox.json" > baseline.json
    - python examples/pipeline/review_gate.py designs/gearbox.json --checks review/checks.json
        --baseline baseline.json --url "$GEARVIB_URL" --junit gearvib-review.xml
  artifacts:
    when: always
    reports:
      junit: gearvib-review.xml
