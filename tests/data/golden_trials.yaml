# FNV-1a 64 of trials.csv of each run of tests/test_golden.cpp: every experiment of
# scenarios/experiments.yaml (`hrisim reproduce --ci --trials 1 -j2`), crowd-crossing and the
# encounter scenarios (`hrisim run FILE --trials 1 -j2`). Written by scripts/update-golden.sh;
# rewrite it only for a change that is meant to change results, and say so in the commit.
trials_per_configuration: 1
jobs: 2
trials_csv_fnv1a64:
  e1-crossing: "9ea8b27da803c20e"
  e2a-corridor: "39b37cb972dfc564"
  e2b-curved-room: "98c22ae99bbbd2f0"
  e3-kitchen: "6e985edcaafd97d6"
  e4-opportunism: "50507411016b7b09"
  e5-lab-crossing: "5d4d102af173866a"
  encounter-suite-corridor: "48bb5e727c3f6dad"
  encounter-suite-crossings: "e193c5fe3f60710f"
  encounter-suite-two-people: "13282a4f180edb5c"
  encounter-suite-group: "e18420c873af124d"
  encounter-suite-people: "871a20b651ce07ee"
  crowd-crossing: "a95137ab52dfbaea"
  encounters-one-person: "99dfb98f30bc2fe1"
  encounters-two-people: "9874bbef2da82a16"
