#!/bin/bash
# The store's lock holds whatever spelling reaches the store: while one jamcampaign runs on
# real.h5, a second one given a symbolic link to it, or a path through "..", stops with status 4
# and leaves the first alone; the link is still a link afterwards. With the lock file removed, a
# second run still stops, and the first takes its lock again.
# Usage: lock_test.sh BIN_FOLDER CAMPAIGN.json
source "$(dirname "$(realpath "$0")")/scratch_run.sh"
fail() { [ -n "${first:-}" ] && kill -CONT "$first" 2>/dev/null; echo "FAIL: $*"; exit 1; }
mkdir sub other
# The first run is stopped inside a job by the test hook (its lock held with it) while the other
# spellings try the store: a first run that ended in between would let a second one find the
# campaign complete and prove nothing.
freeze_after 300 first.frozen "$jamcampaign" "$campaign" --store sub/real.h5 > first.log 2>&1
first=$leader
wait_for_freeze first.frozen || fail "the first run ended before a job was under way: $(tail -3 first.log)"
[ -e sub/real.h5.jobs/status.json ] || fail "the first run made no progress snapshot"
ln -s sub/real.h5 link.h5
ln -s ../sub other/folder-link
for spelling in link.h5 other/../sub/real.h5 ./sub/./real.h5 other/folder-link/real.h5; do
  kill -0 "$first" 2>/dev/null || fail "the first run ended before $spelling was tried; the test proves nothing"
  timeout 60 "$jamcampaign" "$campaign" --store "$spelling" > second.log 2>&1; status=$?
  [ "$status" -eq 4 ] || fail "--store $spelling beside a running campaign gave status $status, not 4: $(tail -3 second.log)"
  grep -q "another jamcampaign is running" second.log || fail "no message about the busy store for $spelling"
done
# The lock file removed: a second run still stops, because the first's progress snapshot names
# a live master; and the first, going on, takes its lock again.
rm sub/real.h5.lock
timeout 60 "$jamcampaign" "$campaign" --store sub/real.h5 > removed.log 2>&1; status=$?
[ "$status" -eq 4 ] || fail "with its lock file removed, a second run gave status $status, not 4: $(tail -3 removed.log)"
grep -q "still runs, though .*real.h5.lock was free" removed.log || fail "no word of the removed lock: $(tail -3 removed.log)"
kill -CONT "$first"
wait "$first" || fail "the first run failed: $(tail -5 first.log)"
grep -q "real.h5.lock was removed or replaced while this run held it; locked again" first.log ||
  fail "the first run did not take its lock again: $(tail -5 first.log)"
[ -L link.h5 ] || fail "the symbolic link was replaced"
[ -e sub/real.h5.jobs ] && fail "job files left after a complete campaign"
compgen -G "sub/real.h5.damaged-*" > /dev/null && fail "the store was set aside"
[ -e link.h5.jobs ] && fail "a job folder beside the link"
echo "ok: a symbolic link, '..', './' and a linked folder reach the same lock; a removed lock file admits no second master"
