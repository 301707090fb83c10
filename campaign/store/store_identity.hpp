#pragma once
/// @file
/// What a store path holds, found without writing anything and without opening anything but a
/// regular file: nothing yet, a store of this campaign, a provably damaged store of this campaign
/// (which may be set aside and rebuilt), or something else, which is refused and left as it is.

#include <string>

#include "plan/campaign_plan.hpp"
#include "store/hdf5_handle.hpp"

namespace jam::campaign {

/// The path holds something that is not a store of this campaign: another campaign's store, or
/// not a store at all (a text file, a folder, a device, a FIFO). It is left as it is.
class StoreMismatch : public StoreError {
 public:
  using StoreError::StoreError;
};

/// The file is a store of this campaign that cannot be opened or read (for example a write cut
/// by SIGKILL): it may be set aside and rebuilt from the job files.
class StoreDamaged : public StoreError {
 public:
  using StoreError::StoreError;
};

/// What inspect_store found.
enum class StoreFinding { absent, this_campaign, damaged_this_campaign };

/// The finding and, for a damaged store, how it is known to be this campaign's and damaged.
struct StoreInspection {
  StoreFinding finding = StoreFinding::absent;
  std::string why;
};

/// Inspects path for the campaign of plan. A damaged store counts as this
/// campaign's only when its write marker names the campaign, or when its bytes still carry the
/// store's format and the campaign's hash (its identity attributes). Throws StoreMismatch for
/// anything else that exists at path, StoreError when path cannot be examined.
StoreInspection inspect_store(const std::string& path, const CampaignPlan& plan);

}  // namespace jam::campaign
