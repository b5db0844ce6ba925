#include "WrongIidPlugin.h"
