#!/usr/bin/env bash
# two_hosts.sh BIN OUT MODEL DURATION REMOTE LOSS [PLANT_ARGS...]
#
# One run of hallux-plant, hallux-planner and hallux-controller on two
# "hosts": two network namespaces joined by a veth pair, multicast routed
# over it, LCM at ttl=1 (as between two machines).  REMOTE (plant, planner
# or controller) runs alone on host B, the other two on host A.  With LOSS
# N > 0, host B's firewall (nftables) drops every N-th LCM datagram it
# receives: loss at that one receiver only.  Nothing leaves the outer
# namespace (unshare -rn), so nothing reaches the real network.
#
# Writes OUT/final.txt (the plant's --final-state), OUT/<process>.txt (each
# one's output) and OUT/dropped.txt; exits with the plant's code.
set -euo pipefail
if [[ "${HALLUX_TWO_HOSTS:-}" != 1 ]]; then
  export HALLUX_TWO_HOSTS=1
  exec unshare -rn "$0" "$@"
fi
bin=$1 out=$2 model=$3 duration=$4 remote=$5 loss=$6
shift 6
mkdir -p "$out"

# Host B: a process of its own holds the second network namespace.
unshare -n sleep 600 &
holder=$!
trap 'kill $holder 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  [[ "$(readlink /proc/$holder/ns/net)" != "$(readlink /proc/self/ns/net)" ]] && break
  sleep 0.01
done
on_b() { nsenter -t "$holder" -n "$@"; }

ip link set lo up
ip link add hallux-a type veth peer name hallux-b
ip link set hallux-b netns "$holder"
# A large MTU keeps every LCM datagram in one packet (the firewall then drops whole messages).
ip addr add 10.77.0.1/24 dev hallux-a
ip link set hallux-a mtu 65535 multicast on up
ip route add 224.0.0.0/4 dev hallux-a
on_b ip link set lo up
on_b ip addr add 10.77.0.2/24 dev hallux-b
on_b ip link set hallux-b mtu 65535 multicast on up
on_b ip route add 224.0.0.0/4 dev hallux-b
if (( loss > 0 )); then
  on_b nft -f - <<NFT
table inet loss {
  chain input {
    type filter hook input priority 0; policy accept;
    iifname "hallux-b" udp dport 7667 numgen inc mod $loss 0 counter drop
  }
}
NFT
fi

url="udpm://239.255.76.67:7667?ttl=1&recv_buf_size=4194304"
run_id=$(( $(od -An -N6 -tu8 /dev/urandom) + 1 ))
where() { if [[ "$1" == "$remote" ]]; then echo on_b; fi; }
pids=()
for p in planner controller; do
  $(where $p) "$bin/hallux-$p" --lcm-url "$url" --model "$model" --run-id "$run_id" > "$out/$p.txt" 2>&1 &
  pids+=($!)
done
rc=0
$(where plant) "$bin/hallux-plant" --lcm-url "$url" --model "$model" --run-id "$run_id" --duration "$duration" \
  --wait-for-plan --quiet --final-state "$out/final.txt" "$@" > "$out/plant.txt" 2>&1 || rc=$?
# The peers end on the plant's end of its run; one that missed it is stopped.
for pid in "${pids[@]}"; do
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
done
if (( loss > 0 )); then
  on_b nft list ruleset | sed -n 's/.*counter packets \([0-9]*\).*/\1/p' > "$out/dropped.txt"
fi
exit "$rc"
