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
  e5-lab-crossing: "2d4db4c25ac1747e"
  encounter-suite-corridor: "4a8178b5b4824d0b"
  encounter-suite-crossings: "36b3df9054d79f64"
  encounter-suite-two-people: "fc918e7d7d006581"
  encounter-suite-group: "ea2081c1b1774da6"
  encounter-suite-people: "a2d45d1d899370f3"
  crowd-crossing: "6ab4b15ab4cd2d1c"
  encounters-one-person: "67754e3cf5c8f542"
  encounters-two-people: "807a547900f1e515"
