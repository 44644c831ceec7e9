# A Sensor killed with SIGKILL (in the handshake, before or after sending an abstraction, in its
# last exchange, or from outside) and resumed from its journal with --resume: the run ends with
# exactly the uninterrupted run's steps, templates, bits, cost and final estimate, on both sides,
# in AS, FI and ASW. The Actor survives, waits for it and re-pairs.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/resume_common.sh"
for f in as fi asw; do baseline $f; done
kill_and_resume sensor as handshake
kill_and_resume sensor as step:0
kill_and_resume sensor as "step:$(last_answered_step as)"
kill_and_resume sensor fi sent:9
kill_and_resume sensor asw "step:$(answered_step asw 3)"
kill_and_resume sensor asw "external:$(answered_step asw 6)"
echo "sensor: $IDENTICAL of 6 resumed runs identical to the uninterrupted ones"
[ $IDENTICAL = 6 ] || fail "not all identical"
