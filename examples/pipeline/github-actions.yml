# GitHub Actions job: review every changed gearbox design against the one on the main branch.
# Copy to .github/workflows/design-review.yml in the repository that holds the designs.
# Needs a reachable gearvib service (GEARVIB_URL secret) and Python with the gearvib
# package (the gate uses its client, gearvib.client).
name: design review
on:
  pull_request:
    paths: ["designs/**.json", "review/checks.json"]

jobs:
  review:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - run: pip install gearvib
      - name: Review against the main branch
        env:
          GEARVIB_URL: ${{ secrets.GEARVIB_URL }}
        run: |
          git show origin/${{ github.base_ref }}:designs/gearbox.json > baseline.json
          python examples/pipeline/review_gate.py designs/gearbox.json \
            --checks review/checks.json --baseline baseline.json \
            --url "$GEARVIB_URL" --junit gearvib-review.xml
      - name: Publish the checks
        if: always()
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: gearvib-review.xml
