# An Actor killed with SIGKILL (in the handshake, in its first step, a middle one, its last exchange
# and its last step, after its last step, or from outside) and resumed from its journal with --resume: the run ends with
# exactly the uninterrupted run's steps, templates, bits, cost and final estimate, on both sides,
# in AS, FI and ASW. The Sensor survives, waits for it and re-pairs.
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/resume_common.sh"
for f in as fi asw; do baseline $f; done
kill_and_resume actor as handshake
kill_and_resume actor as step:0
kill_and_resume actor as "step:$(last_answered_step as)"
kill_and_resume actor as "step:$(last_actor_step as)"
kill_and_resume actor as done
kill_and_resume actor fi step:11
kill_and_resume actor asw "step:$(answered_step asw 4)"
kill_and_resume actor asw external:8
echo "actor: $IDENTICAL of 8 resumed runs identical to the uninterrupted ones"
[ $IDENTICAL = 8 ] || fail "not all identical"
