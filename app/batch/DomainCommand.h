#pragma once
// keelson-batch domain CASE.json [--hull NAME]: the towing-tank domain the case's /domain
// proposes around its hull (io/ship/DomainFromCase.h): L_pp, beam and waterline, the speed
// as U, Fr and Re, the box, the inflow, the patches with their preset conditions (the
// study's Table 2) and the proposed refinement regions, on stdout.
//
// Exit statuses: those of the case file and of the hull (HydrostaticsCommand.h); a case
// without /domain, or a domain that cannot be laid out, is 12 (the case cannot be set up).

#include <string>
#include <vector>

namespace keelson::batch {

int domainCommand(const std::vector<std::string>& args);

}  // namespace keelson::batch
