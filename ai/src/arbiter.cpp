// ArbiterPool: smooth weighted round-robin per resource, with a minimum hold quantum.
#include "deixis/ai/arbiter.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::ai {

ArbiterPool::ArbiterPool(const ArbiterDef& def) : behaviors_(std::max(def.behaviors, 0)), resources_(def.resources) {
    for (ResourceDef& r : resources_) r.quantum = std::max(r.quantum, 1);
    scratch_ = makeScratch();
    resize(def.npcs);
}

ArbiterPool::Scratch ArbiterPool::makeScratch() const {
    const std::size_t cells = resources_.size() * static_cast<std::size_t>(behaviors_);
    return {std::vector<float>(cells, 0.0f), std::vector<int>(cells, -1)};
}

void ArbiterPool::arbitrate(int npc, std::span<const ResourceRequest> requests, std::span<ResourceGrant> grants) {
    arbitrate(npc, requests, grants, scratch_);
}

void ArbiterPool::resize(int npcs) {
    npcs_ = std::max(npcs, 0);
    const std::size_t states = static_cast<std::size_t>(npcs_) * resources_.size();
    credit_.resize(states * static_cast<std::size_t>(behaviors_), 0.0f);
    holder_.resize(states, -1);
    held_.resize(states, 0);
}

void ArbiterPool::reset(int npc) {
    for (int r = 0; r < resources(); ++r) {
        for (int b = 0; b < behaviors_; ++b) credit_[creditIndex(npc, r, b)] = 0.0f;
        holder_[stateIndex(npc, r)] = -1;
        held_[stateIndex(npc, r)] = 0;
    }
}

void ArbiterPool::arbitrate(int npc, std::span<const ResourceRequest> requests, std::span<ResourceGrant> grants,
                            Scratch& scratch) {
    const int nr = resources();
    const std::size_t nb = static_cast<std::size_t>(behaviors_);
    std::fill(scratch.priority.begin(), scratch.priority.end(), 0.0f);
    std::fill(scratch.slot.begin(), scratch.slot.end(), -1);

    // One request per (resource, behavior): the highest priority, ties to the lower slot.
    for (const ResourceRequest& q : requests) {
        if (q.resource < 0 || q.resource >= nr || q.behavior < 0 || q.behavior >= behaviors_) continue;
        if (!(q.priority > 0.0f) || !std::isfinite(q.priority)) continue;
        const std::size_t i = static_cast<std::size_t>(q.resource) * nb + static_cast<std::size_t>(q.behavior);
        const bool better = q.priority > scratch.priority[i] ||
                            (q.priority == scratch.priority[i] && (scratch.slot[i] < 0 || (q.slot >= 0 && q.slot < scratch.slot[i])));
        if (better) {
            scratch.priority[i] = q.priority;
            scratch.slot[i] = q.slot;
        }
    }

    for (int r = 0; r < nr; ++r) {
        const float* prio = scratch.priority.data() + static_cast<std::size_t>(r) * nb;
        const int* slot = scratch.slot.data() + static_cast<std::size_t>(r) * nb;
        float* credit = credit_.data() + creditIndex(npc, r, 0);
        int& holder = holder_[stateIndex(npc, r)];
        int& held = held_[stateIndex(npc, r)];

        float total = 0.0f;
        for (std::size_t b = 0; b < nb; ++b) {
            if (prio[b] > 0.0f) {
                credit[b] += prio[b];
                total += prio[b];
            } else {
                credit[b] = 0.0f;  // idle behaviors bank nothing
            }
        }

        ResourceGrant grant;
        if (total > 0.0f) {
            int winner = -1;
            if (holder >= 0 && prio[holder] > 0.0f && held < resources_[static_cast<std::size_t>(r)].quantum) {
                winner = holder;  // within its quantum the holder keeps the resource
            } else {
                for (int b = 0; b < behaviors_; ++b) {
                    if (!(prio[b] > 0.0f)) continue;
                    if (winner < 0 || credit[b] > credit[winner] ||
                        (credit[b] == credit[winner] && prio[b] > prio[winner]))
                        winner = b;
                }
            }
            credit[winner] -= total;
            held = winner == holder ? held + 1 : 1;
            holder = winner;
            grant.behavior = winner;
            grant.slot = slot[winner];
            grant.priority = prio[winner];
        } else {
            holder = -1;
            held = 0;
        }
        if (static_cast<std::size_t>(r) < grants.size()) grants[static_cast<std::size_t>(r)] = grant;
    }
}

}  // namespace deixis::ai
