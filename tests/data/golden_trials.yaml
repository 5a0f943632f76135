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
  e5-lab-crossing: "2d4db4c25ac1747e"
  encounter-suite-corridor: "a7262a1be0039cbc"
  encounter-suite-crossings: "36b3df9054d79f64"
  encounter-suite-two-people: "e2fed1603a3d2a07"
  encounter-suite-group: "284e22a68dda4825"
  encounter-suite-people: "871a20b651ce07ee"
  crowd-crossing: "bd2e1474d3e93a95"
  encounters-one-person: "f8c82d0e248b8cd1"
  encounters-two-people: "397159bbca2aa0d9"
