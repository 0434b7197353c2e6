# GitHub Classroom autograding for the LightLab exercises (docs/grading.md, "GitHub Classroom").
# `tests/grading/export-handout DEST --git` copies this file to DEST/.github/workflows/classroom.yml:
# it runs in the students' repositories, not in the course repository.
# One step per exercise: it earns the exercise's visible points (edge cases + random inputs) when all
# of its visible checks pass (tests/grade --require-full). The hidden checks are not in the handout;
# Gradescope runs them. Keep the max-score values equal to exercises/manifest.json (ctest
# grading.classroom_workflow_points checks it).
name: Autograding Tests
"on":
  - push
  - repository_dispatch
  - workflow_dispatch
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    runs-on: ubuntu-24.04
    if: github.actor != 'github-classroom[bot]'
    steps:
      - name: Checkout code
        uses: actions/checkout@v4
      - name: Install the compiler and libraries
        run: |
          sudo apt-get update -q
          sudo apt-get install -y -q --no-install-recommends build-essential cmake pkg-config \
            libglm-dev nlohmann-json3-dev libstb-dev libhwy-dev
      # tests/grade exits 0 whatever the score, and 3 when the grader itself did not build: then this
      # step fails visibly, instead of every exercise's step scoring 0 as if the code were wrong.
      - name: Build the grader and show the score table
        run: tests/grade --no-details
      - name: "ex01 Lambert diffuse"
        id: ex01
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex01 Lambert diffuse"
          command: "tests/grade --only ex01 --require-full ex01"
          timeout: 10
          max-score: 4
      - name: "ex02 Ambient + diffuse"
        id: ex02
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex02 Ambient + diffuse"
          command: "tests/grade --only ex02 --require-full ex02"
          timeout: 10
          max-score: 4
      - name: "ex03 Reflection vector r"
        id: ex03
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex03 Reflection vector r"
          command: "tests/grade --only ex03 --require-full ex03"
          timeout: 10
          max-score: 4
      - name: "ex04 Phong specular"
        id: ex04
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex04 Phong specular"
          command: "tests/grade --only ex04 --require-full ex04"
          timeout: 10
          max-score: 6
      - name: "ex05 Half vector h"
        id: ex05
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex05 Half vector h"
          command: "tests/grade --only ex05 --require-full ex05"
          timeout: 10
          max-score: 5
      - name: "ex06 Blinn-Phong specular"
        id: ex06
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex06 Blinn-Phong specular"
          command: "tests/grade --only ex06 --require-full ex06"
          timeout: 10
          max-score: 5
      - name: "ex07 Point light: l and attenuation"
        id: ex07
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex07 Point light: l and attenuation"
          command: "tests/grade --only ex07 --require-full ex07"
          timeout: 10
          max-score: 6
      - name: "ex08 Spot factor"
        id: ex08
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex08 Spot factor"
          command: "tests/grade --only ex08 --require-full ex08"
          timeout: 10
          max-score: 6
      - name: "ex09 Goniometric table lookup"
        id: ex09
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex09 Goniometric table lookup"
          command: "tests/grade --only ex09 --require-full ex09"
          timeout: 10
          max-score: 5
      - name: "ex10 Full model, several lights"
        id: ex10
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex10 Full model, several lights"
          command: "tests/grade --only ex10 --require-full ex10"
          timeout: 10
          max-score: 7
      - name: "ex11 Hue-preserving display"
        id: ex11
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex11 Hue-preserving display"
          command: "tests/grade --only ex11 --require-full ex11"
          timeout: 10
          max-score: 4
      - name: "ex12 Match Blinn-Phong q to Phong p"
        id: ex12
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex12 Match Blinn-Phong q to Phong p"
          command: "tests/grade --only ex12 --require-full ex12"
          timeout: 10
          max-score: 4
      - name: "ex13 Area light: stratified diffuse"
        id: ex13
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex13 Area light: stratified diffuse"
          command: "tests/grade --only ex13 --require-full ex13"
          timeout: 10
          max-score: 6
      - name: "ex14 Spectrum to XYZ and linear sRGB"
        id: ex14
        uses: classroom-resources/autograding-command-grader@v1
        with:
          test-name: "ex14 Spectrum to XYZ and linear sRGB"
          command: "tests/grade --only ex14 --require-full ex14"
          timeout: 10
          max-score: 4
      - name: Autograding Reporter
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          EX01_RESULTS: "${{steps.ex01.outputs.result}}"
          EX02_RESULTS: "${{steps.ex02.outputs.result}}"
          EX03_RESULTS: "${{steps.ex03.outputs.result}}"
          EX04_RESULTS: "${{steps.ex04.outputs.result}}"
          EX05_RESULTS: "${{steps.ex05.outputs.result}}"
          EX06_RESULTS: "${{steps.ex06.outputs.result}}"
          EX07_RESULTS: "${{steps.ex07.outputs.result}}"
          EX08_RESULTS: "${{steps.ex08.outputs.result}}"
          EX09_RESULTS: "${{steps.ex09.outputs.result}}"
          EX10_RESULTS: "${{steps.ex10.outputs.result}}"
          EX11_RESULTS: "${{steps.ex11.outputs.result}}"
          EX12_RESULTS: "${{steps.ex12.outputs.result}}"
          EX13_RESULTS: "${{steps.ex13.outputs.result}}"
          EX14_RESULTS: "${{steps.ex14.outputs.result}}"
        with:
          runners: ex01,ex02,ex03,ex04,ex05,ex06,ex07,ex08,ex09,ex10,ex11,ex12,ex13,ex14
