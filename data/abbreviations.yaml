# Abbreviations of the thesis, for the companion book's glossary.
# Entries with in_thesis_list: true are transcribed from the thesis's "List of Abbreviations and Acronyms"
# (front matter); the others were compiled by us: abbreviations the text uses without listing them
# (used_in_thesis_text: true) and a few this companion book itself uses (used_in_thesis_text: false).
# first_section: thesis section of the first use in the body text (Chapter 1 onward, found by a whole-word,
# case-sensitive search; plural "s" allowed); null when the body never uses the abbreviation.
- abbr: AAAI
  meaning: Association for the Advancement of Artificial Intelligence
  first_section: '2.3'
  in_thesis_list: true
  used_in_thesis_text: true
  note: Also the author handle of a web source (bib key aaai2013).
- abbr: AB
  meaning: Ascending Branch
  first_section: 1.1.2.6
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: AI
  meaning: Artificial Intelligence
  first_section: '2.1'
  in_thesis_list: true
  used_in_thesis_text: true
  note: Also the author handle of a web source (bib key ai2011).
- abbr: BCI
  meaning: Brain Computer Interface
  first_section: null
  in_thesis_list: true
  used_in_thesis_text: false
- abbr: CF
  meaning: Climbing Fibers
  first_section: 1.1.2.6
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: CMAC
  meaning: Cerebellar Model Articulation Controller
  first_section: 1.1.1
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: CNS
  meaning: Computational Neuro Science
  first_section: 1.1.2.1
  in_thesis_list: true
  used_in_thesis_text: true
  note: In the text 'CNS' appears only as the author handle of a web source (CNS, 2007 = 'CNS Clinic-Jordan', bib key cns2007),
    not with the listed meaning.
- abbr: DHP
  meaning: Denavit-Hartenberg Parameters
  first_section: null
  in_thesis_list: true
  used_in_thesis_text: false
  note: Not used as an abbreviation in the text; Table 4.2 spells out Denavit-Hartenberg parameters.
- abbr: DOF
  meaning: Degree Of Freedom
  first_section: '1.7'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: EBL
  meaning: Explanation-Based Learning
  first_section: '2.2'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: EDA
  meaning: Estimating Distributions Algorithm
  first_section: '3.3'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: EDAQ
  meaning: Estimating Distributions Algorithm Q-learning
  first_section: '3.3'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: FCMAC
  meaning: Fuzzy Cerebellar Model Articulation Controller
  first_section: 1.1.1
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: FQL
  meaning: Fuzzy Q-Learning
  first_section: 5.2.4
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: FRL
  meaning: Fuzzy Reinforcement Learning
  first_section: '2.5'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: GC
  meaning: Golgi Cells
  first_section: 1.1.2.6
  in_thesis_list: true
  used_in_thesis_text: true
  note: The text expands GC as Golgi cells (§1.1.2.6); in cerebellar anatomy GC more often abbreviates granule cells.
- abbr: HCFCMAC
  meaning: Hierarchically Clustered Fuzzy Cerebellar Model Articulation Controller
  first_section: '1.2'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: LTD
  meaning: Long-Term Depression
  first_section: 1.1.2.7
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: LTP
  meaning: Long-Term Potentiation
  first_section: 1.1.2.7
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: MDP
  meaning: Markovian Decision making Processes
  first_section: '3.3'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: MIMO CMAC
  meaning: Multi Input Multi Output (MIMO) CMAC state space
  first_section: null
  in_thesis_list: true
  used_in_thesis_text: false
  note: Not used in the text.
- abbr: MRI
  meaning: Magnetic Resonance Image
  first_section: null
  in_thesis_list: true
  used_in_thesis_text: false
- abbr: NN
  meaning: Neural Network
  first_section: null
  in_thesis_list: true
  used_in_thesis_text: false
- abbr: PC
  meaning: Purkinje Cells
  first_section: 1.1.2.6
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: PF
  meaning: Parallel Fibers
  first_section: 1.1.2.6
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: RL
  meaning: Reinforcement Learning
  first_section: '3.3'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: SIMO-CMAC
  meaning: Single Output Single Input CMAC
  first_section: null
  in_thesis_list: true
  used_in_thesis_text: false
  note: Meaning as printed in the list ('Single Output Single Input'); the letters suggest single-input multiple-output. Not
    used in the text.
- abbr: SOFQL
  meaning: Semi On-line Fuzzy Q-learning
  first_section: '5.1'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: SOQL
  meaning: Semi On-line Q-learning
  first_section: null
  in_thesis_list: true
  used_in_thesis_text: false
- abbr: TD
  meaning: Temporal-Difference
  first_section: '2.5'
  in_thesis_list: true
  used_in_thesis_text: true
- abbr: MF
  meaning: Mossy Fibers
  first_section: 1.1.2.6
  in_thesis_list: false
  used_in_thesis_text: true
- abbr: TSK
  meaning: Takagi-Sugeno-Kang (fuzzy model)
  first_section: '4.2'
  in_thesis_list: false
  used_in_thesis_text: true
  note: Not in the thesis's list; the text uses 'TSK-type fuzzy model' (§4.2) without expanding it.
- abbr: FIS
  meaning: Fuzzy Inference System
  first_section: 5.2.4
  in_thesis_list: false
  used_in_thesis_text: true
- abbr: TAE
  meaning: Total Absolute Error
  first_section: '4.5'
  in_thesis_list: false
  used_in_thesis_text: true
- abbr: RMSE
  meaning: Root Mean Square Error
  first_section: '4.5'
  in_thesis_list: false
  used_in_thesis_text: true
- abbr: COR
  meaning: Cell Occupancy Rate
  first_section: 4.6.5
  in_thesis_list: false
  used_in_thesis_text: true
  note: Defined in §4.6.5 as trained cells divided by total cells (Table 4.3).
- abbr: AJA
  meaning: Average of Joint Angle
  first_section: 4.6.5
  in_thesis_list: false
  used_in_thesis_text: true
  note: Table 4.3 performance measure.
- abbr: AJV
  meaning: Average of Joint Velocity
  first_section: 4.6.5
  in_thesis_list: false
  used_in_thesis_text: true
  note: Table 4.3 performance measure.
- abbr: GA
  meaning: Genetic Algorithm
  first_section: 1.1.1
  in_thesis_list: false
  used_in_thesis_text: true
- abbr: DH
  meaning: Denavit-Hartenberg (convention)
  first_section: null
  in_thesis_list: false
  used_in_thesis_text: false
  note: Used in this book for Table 4.2 / §4.6.4.
- abbr: IK
  meaning: Inverse Kinematics
  first_section: null
  in_thesis_list: false
  used_in_thesis_text: false
  note: Used in this book for §4.6.1-4.6.3 and §6.3.1.2.1.
- abbr: CoM
  meaning: Centre of Mass
  first_section: null
  in_thesis_list: false
  used_in_thesis_text: false
  note: Used in this book for the trunk/link mass centres of §6.2.
