# FNV-1a 64 of trials.csv of each run of tests/test_golden.cpp: every experiment of
# scenarios/experiments.yaml (`hrisim reproduce --ci --trials 1 -j2`), crowd-crossing and the
# encounter scenarios (`hrisim run FILE --trials 1 -j2`). Written by scripts/update-golden.sh;
# rewrite it only for a change that is meant to change results, and say so in the commit.
trials_per_configuration: 1
jobs: 2
trials_csv_fnv1a64:
  e1-crossing: "d1f1071440c63237"
  e2a-corridor: "44ce011f63465dde"
  e2b-curved-room: "4c788aeb666229df"
  e3-kitchen: "25d18582f8ff130e"
  e4-opportunism: "d14862520e4aa931"
  e5-lab-crossing: "4dacb41c2317ef5d"
  crowd-crossing: "0b3e8f4c498fe168"
  encounters-one-person: "76d2bf80bf922a82"
  encounters-two-people: "1c36143ca261a376"
