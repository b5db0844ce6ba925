#include "BadMetadataPlugin.h"
