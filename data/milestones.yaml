# Milestones reviewed in the thesis's Chapter 2 (§2.1-2.6), plus the Q-learning origin the thesis dates in §3.3.
# Source of each row: the thesis section given in `section`; `event` is our own short paraphrase.
# bib_key: a key of book/references.bib, or null when the thesis names the work but its reference list has no entry.
# year: the year the thesis states in the text; when the text gives none, the year of the cited reference-list
# entry is used and `note` says so. `approximate: true` marks years the thesis gives only loosely ("late 70s").
# topic: robotics | ai | cognition | cerebellum_cmac | rl | locomotion (used to colour the Ch2 timeline figure).
- year: 1818
  event: Mary Shelley's novel Frankenstein, an early artificial-being story
  bib_key: null
  section: '2.1'
  topic: robotics
- year: 1921
  event: Karel Čapek's play R.U.R. introduces the word "robot" (Czech robota, forced labour)
  bib_key: legacy2011
  section: '2.1'
  topic: robotics
  note: Printed as "Rostrum's Universal Robots"; the etymology is sourced to farlex2013.
- year: 1932
  event: Freud's id/ego/super-ego model of the mind, reviewed as a view of behaviour
  bib_key: freud1932
  section: '2.2'
  topic: cognition
- year: 1935
  event: Film portrayal of the robot as a monster (Boris Karloff)
  bib_key: null
  section: '2.1'
  topic: robotics
  note: Cited as (Karloff, 1935); no such entry in the reference list.
- year: 1935
  event: Turing's universal computing machine
  bib_key: hodges2007
  section: '2.1'
  topic: ai
  note: The thesis dates it to the same year as the 1935 film; we keep the thesis's year.
- year: 1941
  event: Turing begins discussing machine chess and other 'intelligent' tasks
  bib_key: hodges2007
  section: '2.1'
  topic: ai
- year: 1945
  event: Turing argues computable operations can imitate mental functions
  bib_key: hodges2007
  section: '2.1'
  topic: ai
- year: 1950
  event: Turing's paper 'Computing Machinery and Intelligence'
  bib_key: hodges2007
  section: '2.1'
  topic: ai
- year: 1950
  event: Asimov's I, Robot recasts robots as companions
  bib_key: asimov1950
  section: '2.1'
  topic: robotics
- year: 1964
  event: Arbib links brain research and machines (Brains, Machines and Mathematics)
  bib_key: arbib1964
  section: '2.2'
  topic: cognition
- year: 1965
  event: McCarthy's LISP 1.5 Programmer's Manual
  bib_key: mccarthy2012
  section: '2.1'
  topic: ai
- year: 1967
  event: Becket and Chang study the kinematic gait by minimum energy (swing-leg theory)
  bib_key: becket1967
  section: '2.5'
  topic: locomotion
- year: 1968
  event: Winograd starts the SHRDLU natural-language program at MIT (1968-1970)
  bib_key: winograd1971
  section: '2.3'
  topic: ai
- year: 1969
  event: Marr's theory of the cerebellar cortex
  bib_key: marr1969
  section: '2.4'
  topic: cerebellum_cmac
  note: §2.4 places it 3 years before Albus 1971, i.e. 1968; the reference list gives 1969, which we use.
- year: 1971
  event: Albus's theory of cerebellar function
  bib_key: albus1971
  section: '2.4'
  topic: cerebellum_cmac
- year: 1972
  event: Winograd's book 'Understanding Natural Language'
  bib_key: null
  section: '2.3'
  topic: ai
  note: Not in the reference list (winograd1971 is the SHRDLU report).
- year: 1975
  event: Albus proposes the CMAC for manipulator control
  bib_key: albus1975
  section: '2.4'
  topic: cerebellum_cmac
  note: §2.4 names the CMAC without a year; the year is that of the reference-list entry (also albus1975b).
- year: 1978
  event: MYCIN and MECHO expert systems open the 'modern period' of AI
  bib_key: null
  section: '2.3'
  topic: ai
  approximate: true
  note: 'Thesis: ''approximately in the late 70s''; 1978 is our placeholder inside that range.'
- year: 1979
  event: AAAI (then the American Association for AI) is founded
  bib_key: aaai2013
  section: '2.3'
  topic: ai
- year: 1986
  event: Khatib's real-time obstacle avoidance with artificial potential fields
  bib_key: khatib1986
  section: '2.6'
  topic: robotics
- year: 1989
  event: Watkins introduces Q-learning
  bib_key: null
  section: '3.3'
  topic: rl
  note: Dated 1989 in §3.3 ('1989, 1992'); the reference list has only the 1992 paper (watkins1992).
- year: 1990
  event: Miller, Glanz and Kraft present CMAC as an alternative to back-propagation
  bib_key: miller1990
  section: '2.5'
  topic: cerebellum_cmac
- year: 1990
  event: McGeer's passive dynamic walker
  bib_key: null
  section: '2.5'
  topic: locomotion
  note: Cited as (McGeer, 1990); no such entry in the reference list.
- year: 1992
  event: Watkins and Dayan publish Q-learning and its convergence
  bib_key: watkins1992
  section: '3.3'
  topic: rl
- year: 1992
  event: Q-learning described as an off-policy temporal-difference method (TD(λ) convergence)
  bib_key: dayan1992
  section: '2.5'
  topic: rl
- year: 1994
  event: Berenji's fuzzy Q-learning for fuzzy dynamic programming
  bib_key: berenji1994
  section: '2.5'
  topic: rl
- year: 1994
  event: Newell's problem-space view of cognition (Unified Theories of Cognition)
  bib_key: newell1994
  section: '2.5'
  topic: cognition
- year: 1994
  event: Cohen's explanation-based learning of control knowledge
  bib_key: cohen1994
  section: '2.2'
  topic: ai
- year: 1995
  event: Barto frames reinforcement learning around exploration vs exploitation
  bib_key: barto1995a
  section: '2.5'
  topic: rl
- year: 2003
  event: Carreras, Ridao and El-Fakdi's semi-online neural Q-learning for real-time robots
  bib_key: carreras2003
  section: '2.5'
  topic: rl
- year: 2004
  event: The film I, Robot (Vintar and Goldsman) revisits Asimov
  bib_key: null
  section: '2.1'
  topic: robotics
- year: 2005
  event: Lin, Mei and Wang's neural optimal control of manipulators with CMAC
  bib_key: lin2005
  section: '2.5'
  topic: cerebellum_cmac
- year: 2007
  event: Teddy, Lai and Quek's hierarchically clustered adaptive-quantisation CMAC, the basis of HCFCMAC
  bib_key: teddy2007
  section: '2.5'
  topic: cerebellum_cmac
- year: 2007
  event: Chestnutt's navigation planning for legged robots (foot placement for balance)
  bib_key: chestnutt2007
  section: '2.6'
  topic: locomotion
- year: 2009
  event: Watanabe's fuzzy Q-learning with modular fuzzy models and parallel learning
  bib_key: watanabe2009
  section: '2.5'
  topic: rl
- year: 2009
  event: Piezoelectric ceramic sensors to improve biped walking
  bib_key: nakayatna2009
  section: '2.5'
  topic: locomotion
- year: 2010
  event: Arbib's mirror-neuron account of action and language
  bib_key: arbib2010
  section: '2.2'
  topic: cognition
- year: 2010
  event: Kim et al. add a swing-foot height term to biped walking control via a haptic controller
  bib_key: kim2010
  section: '2.5'
  topic: locomotion
- year: 2011
  event: Suzuki and Takahashi plan avoidance steps from predicted obstacle positions
  bib_key: suzuki2011
  section: '2.5'
  topic: locomotion
- year: 2012
  event: Righetti and Schaal's quadratic programming for inverse dynamics with contact forces
  bib_key: righetti2012
  section: '2.5'
  topic: robotics
