# The thesis's case studies (issue 18), one folder each under scenarios/case-studies/: their checks
# run under the CTest label `case`.
