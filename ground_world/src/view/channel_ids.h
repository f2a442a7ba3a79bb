// One rule for channel ids, wherever channels are kept: id 0 takes the next
// free id, and an id taken already is refused. Internal.
#ifndef HEXSWARM_VIEW_CHANNEL_IDS_H_
#define HEXSWARM_VIEW_CHANNEL_IDS_H_

#include <map>
#include <string>

#include "hexswarm/view/view_channel.h"

namespace hexswarm::view {

// Sets channel->id when 0; throws ViewError naming both topics when taken.
inline void AssignChannelId(const std::map<ChannelId, ViewChannel>& channels, ViewChannel* channel) {
  if (channel->id == 0) channel->id = channels.empty() ? 1 : channels.rbegin()->first + 1;
  const auto taken = channels.find(channel->id);
  if (taken != channels.end()) {
    throw ViewError("view: channel id " + std::to_string(channel->id) + " given twice (" +
                    taken->second.topic + ", " + channel->topic + ")");
  }
}

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_CHANNEL_IDS_H_
