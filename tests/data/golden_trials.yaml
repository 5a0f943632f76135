# FNV-1a 64 of trials.csv of each run of tests/test_golden.cpp: every experiment of
# scenarios/experiments.yaml (`hrisim reproduce --ci --trials 1 -j2`), crowd-crossing and the
# encounter scenarios (`hrisim run FILE --trials 1 -j2`). Written by scripts/update-golden.sh;
# rewrite it only for a change that is meant to change results, and say so in the commit.
trials_per_configuration: 1
jobs: 2
trials_csv_fnv1a64:
  e1-crossing: "9ea8b27da803c20e"
  e2a-corridor: "a68b6ec90fcca6da"
  e2b-curved-room: "98c22ae99bbbd2f0"
  e3-kitchen: "6e985edcaafd97d6"
  e4-opportunism: "50507411016b7b09"
  e5-lab-crossing: "5d4d102af173866a"
  encounter-suite-corridor: "07167805a28fc008"
  encounter-suite-crossings: "e193c5fe3f60710f"
  encounter-suite-two-people: "13282a4f180edb5c"
  encounter-suite-group: "0a1f1b197f0c529a"
  encounter-suite-people: "871a20b651ce07ee"
  crowd-crossing: "bd2e1474d3e93a95"
  encounters-one-person: "b49d9ee1bd06df02"
  encounters-two-people: "9874bbef2da82a16"
