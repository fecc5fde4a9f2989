# GitHub Classroom autograding: on every push, build this tree and grade the visible tests
# (`./lab grade`, the same table you get on your machine), then report the points to GitHub
# Classroom. The hidden tests run only on the course's autograder.
name: Autograding Tests
"on":
  - push
  - workflow_dispatch
  - repository_dispatch
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    # The reporter posts the points on the check run of this name.
    name: Autograding Tests
    runs-on: ubuntu-latest
    # The tree's own platform: ./lab installs the Debian packages it needs (as root here).
    container: debian:12
    if: github.actor != 'github-classroom[bot]'
    timeout-minutes: 60
    steps:
      - name: Check out the repository
        uses: actions/checkout@v4
      - name: Build and grade the visible tests
        id: dgp
        run: bash .github/classroom/grade.sh classroom-result.json
      - name: Autograding Reporter
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          DGP_RESULTS: "${{ steps.dgp.outputs.result }}"
        with:
          runners: dgp
