//! FMU import (work in progress).
