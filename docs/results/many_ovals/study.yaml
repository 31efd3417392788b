# The default learners' recipe for `ebnn-drake reproduce`: the study's (100 one-lap standing
# starts, recovery noise on odd episodes, starts off the line and turned), each episode on its
# own oval drawn within 8-24 m straights, 4-9 m radius, 2.2-3.6 m width; the GPS net then
# reads the oval as an input. The experiments drive the config's oval (the default one).
#   ebnn-drake reproduce --profile cpu --study docs/results/many_ovals/study.yaml --out runs/study_ovals
random_track: [8.0, 24.0, 4.0, 9.0, 2.2, 3.6]
